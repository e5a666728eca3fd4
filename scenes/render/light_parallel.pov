// A parallel light: parallel shadows, the same direction everywhere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.5, 0> angle 50 }
light_source { <3, 5, -2> color rgb 1 parallel point_at <0, 0, 0> }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { <-1.2, 0.6, 0>, 0.6 pigment { color rgb <0.9, 0.4, 0.3> } }
cylinder { <1, 0, 0.5>, <1, 1.4, 0.5>, 0.25 pigment { color rgb <0.3, 0.6, 0.9> } }
box { <-0.3, 0, -1.5>, <0.3, 0.3, -0.9> pigment { color rgb <0.4, 0.8, 0.4> } }
