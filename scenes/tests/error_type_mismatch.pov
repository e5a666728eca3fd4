// A string where a number is needed.
// expect error: error_type_mismatch.pov:6:13: string
#version 3.7;
#declare S = "text";
// the radius must be a float
sphere { 0, S }
