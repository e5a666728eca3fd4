// Strings cannot be added; the error names the operand.
// expect error: error_type_string_plus.pov:4:18: string
#version 3.7;
#declare S = 1 + "abc";
