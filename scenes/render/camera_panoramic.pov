// camera { panoramic }: POV-Ray 3.7's projection (tracepixel.cpp CreateCameraRay).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { panoramic location <0, 1.2, -3> look_at <0, 0.8, 0> }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.3 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.8, 0.3, 0.2> } finish { phong 0.5 } }
sphere { <-2.2, 0.5, 0.5>, 0.5 pigment { color rgb <0.2, 0.7, 0.3> } }
box { <1.5, 0, -0.5>, <2.5, 1, 0.5> pigment { color rgb <0.2, 0.4, 0.9> } }
sphere { <0, 1, -6>, 1 pigment { color rgb <0.9, 0.9, 0.2> } }
