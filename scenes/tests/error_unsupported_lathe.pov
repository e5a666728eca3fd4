// Unsupported objects are errors that name the feature.
// expect error: error_unsupported_lathe.pov:4:1: lathe
#version 3.7;
lathe { linear_spline 3, <0, 0>, <1, 1>, <0, 2> }
