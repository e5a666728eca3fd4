// isosurface is not supported.
// expect error: error_unsupported_isosurface.pov:4:1: isosurface
#version 3.7;
isosurface { function { x * x + y * y + z * z - 1 } }
