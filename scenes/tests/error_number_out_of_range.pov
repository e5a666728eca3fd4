// A number literal too large for a double.
// expect error: error_number_out_of_range.pov:4:14: out of range
#version 3.7;
#declare A = 1e999;
