// Array index past the end is an error at the index.
// expect error: error_array_index.pov:5:16: out of
#version 3.7;
#declare A = array[3] { 1, 2, 3 };
#declare B = A[3];
