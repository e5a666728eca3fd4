// "default { ... }" without '#' is the same scene item (POV-Ray's Parse_Frame takes it), and it
// renders like POV-Ray.
// expect: objects[0].material.finish.ambient = [0.1, 0.1, 0.1]
// expect: objects[1].material.finish.ambient = [0.3, 0.3, 0.3]
// expect: objects[1].material.pigment.color = [1, 1, 0, 0, 0]
#version 3.7;
camera { location <0, 0, -4> look_at 0 }
light_source { <-3, 5, -6> color rgb 1 }
sphere { <-1, 0, 0>, 0.8 }
default { texture { pigment { rgb <1, 1, 0> } finish { ambient 0.3 } } }
sphere { <1, 0, 0>, 0.8 }
