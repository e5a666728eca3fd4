// A finish block inside a texture, or on an object, changes that texture's finish in place
// (Parse_Finish on the texture's own): a declared texture's finish keeps what the block does
// not set. A declared finish starts from the default texture's.
// expect: objects[0].material.finish.phong = 0.8
// expect: objects[0].material.finish.brilliance = 6
// expect: objects[0].material.finish.reflection.max = [0.25, 0.25, 0.25]
// expect: objects[1].material.finish.phong = 0.8
// expect: objects[1].material.finish.diffuse = 0.4
// expect: objects[2].material.finish.phong = 0
// expect: objects[2].material.finish.diffuse = 0.4
#version 3.7;
camera { location -5 * z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
#declare T = texture { pigment { rgb 0.2 } finish { brilliance 6 phong 0.8 } }
sphere { 0, 1 texture { T finish { reflection 0.25 } } }
sphere { 0, 1 texture { T } finish { diffuse 0.4 } }
#declare F = finish { diffuse 0.4 }
sphere { 0, 1 texture { T finish { F } } }
