// --skip-unsupported turns unsupported items into warnings and leaves
// them out; everything else is kept.
// args: --skip-unsupported
// expect warning: skip_unsupported.pov:12:1: warning:
// expect warning: torus
// expect warning: isosurface
// expect: len(objects) = 2
// expect: objects[0].type = "sphere"
// expect: objects[1].type = "box"
#version 3.7;
sphere { 0, 1 }
torus { 1, 0.25 }
isosurface { function { x * x + y * y + z * z - 1 } }
box { 0, 1 }
