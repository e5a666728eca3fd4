// Reading an element that was never set.
// expect error: error_array_uninitialised.pov:5:14: 'A'
#version 3.7;
#declare A = array[3];
#declare B = A[1] + 1;
