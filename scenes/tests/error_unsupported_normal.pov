// Unsupported texture features are errors that name the feature
// (normal { } as a whole is not supported).
// expect error: error_unsupported_normal.pov:5:33: normal
#version 3.7;
sphere { 0, 1 pigment { rgb 1 } normal { bumps 0.5 } }
