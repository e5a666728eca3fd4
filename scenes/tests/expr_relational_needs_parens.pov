// POV-Ray parses comparison operators only inside parentheses (or in an
// #if/#while condition and function arguments): in a #declare the
// expression ends before '<', and POV-Ray then wants the ';'.
// expect error: expr_relational_needs_parens.pov:6:20: ';'
#version 3.7;
#declare A = 1 + 2 < 4;
