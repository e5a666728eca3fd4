// #default changes the texture of the objects that follow.
// expect: objects[0].material.finish.ambient = [0.1, 0.1, 0.1]
// expect: objects[1].material.finish.ambient = [0.3, 0.3, 0.3]
// expect: objects[1].material.pigment.color = [1, 1, 0, 0, 0]
// expect: objects[2].material.finish.ambient = [0.3, 0.3, 0.3]
// expect: objects[2].material.pigment.color = [0, 0, 0, 0, 0]
#version 3.7;
sphere { 0, 1 }
#default { texture { pigment { rgb <1, 1, 0> } finish { ambient 0.3 } } }
sphere { 0, 1 }
sphere { 0, 1 pigment { rgb 0 } }
