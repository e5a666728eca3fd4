// Since #version 3.5 a float/vector/colour #declare needs its ';'. POV-Ray
// reports the token that follows the expression (the sphere on line 7).
// expect error: error_declare_missing_semicolon.pov:7:1: ';'
#version 3.7;
#declare A = 1 + 2
// the next token is where the ';' was expected
sphere { 0, A }
