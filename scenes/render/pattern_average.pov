// average of a pigment_map (weights given and left out), wrinkles, dents, bumps and the
// density-like patterns planar, spherical, cylindrical and boxed.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-5, 9, -7> color rgb 1 }
plane { y, 0 pigment { average pigment_map { [1 gradient x scale 0.7] [2 wood color_map { [0 rgb <1, 0.5, 0>] [1 rgb 0] } scale 0.3] [checker color rgb <0, 0, 1> color rgb 1] } } }
sphere { <-2.2, 0.8, 0>, 0.8 pigment { wrinkles color_map { [0 rgb 0] [1 rgb <1, 0.9, 0.7>] } scale 0.3 } }
sphere { <0, 0.8, 0>, 0.8 pigment { dents color_map { [0 rgb <0.1, 0.3, 0.1>] [0.3 rgb 1] } scale 0.2 } }
sphere { <2.2, 0.8, 0>, 0.8 pigment { bumps color_map { [0 rgb <0.5, 0, 0>] [1 rgb <1, 1, 0>] } scale 0.15 } }
sphere { <-2.7, 2.6, 1.5>, 0.55 pigment { planar scale 0.4 translate y*2.6 } }
sphere { <-0.9, 2.6, 1.5>, 0.55 pigment { spherical color_map { [0 rgb <0, 0, 0.5>] [1 rgb <1, 1, 0>] } scale 0.6 translate <-0.9, 2.6, 1.2> } }
sphere { <0.9, 2.6, 1.5>, 0.55 pigment { cylindrical scale 0.5 translate <0.9, 0, 1.5> } }
sphere { <2.7, 2.6, 1.5>, 0.55 pigment { boxed color_map { [0 rgb <0.3, 0, 0.3>] [1 rgb 1] } scale 0.5 translate <2.7, 2.6, 1.2> } }
