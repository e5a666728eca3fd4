// --skip-unsupported drops an unsupported normal pattern but keeps the object and
// the rest of its texture.
// args: --skip-unsupported
// expect warning: skip_unsupported_normal.pov:9:50: warning: unsupported feature 'facets in a normal'
// expect: len(objects) = 1
// expect: objects[0].material.pigment.color = [1, 0, 0, 0, 0]
// expect: objects[0].material.finish.phong = 1
#version 3.7;
sphere { 0, 1 pigment { rgb <1, 0, 0> } normal { facets 0.5 scale 0.1 } finish { phong 1 } }
