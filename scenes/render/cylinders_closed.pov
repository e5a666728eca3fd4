// Closed cylinders in several orientations.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
cylinder { <-1.6, 0, 0>, <-1.6, 1.5, 0>, 0.5 pigment { color rgb <0.9, 0.3, 0.2> } }
cylinder { <-0.5, 0.4, -1>, <1, 0.4, 0.8>, 0.4 pigment { color rgb <0.3, 0.8, 0.3> } }
cylinder { <1.6, 0.3, -1>, <2, 1.4, -0.5>, 0.3 pigment { color rgb <0.2, 0.4, 0.9> } }
