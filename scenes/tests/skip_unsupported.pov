// --skip-unsupported turns unsupported items into warnings and leaves
// them out; everything else is kept.
// args: --skip-unsupported
// expect warning: skip_unsupported.pov:12:1: warning:
// expect warning: lathe
// expect warning: isosurface
// expect: len(objects) = 2
// expect: objects[0].type = "sphere"
// expect: objects[1].type = "box"
#version 3.7;
sphere { 0, 1 }
lathe { linear_spline 3, <0, 0>, <1, 1>, <0, 2> }
isosurface { function { x * x + y * y + z * z - 1 } }
box { 0, 1 }
