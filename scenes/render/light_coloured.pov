// Coloured lights on coloured pigments: red, green and blue lights, overlapping shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.5, 0> angle 50 }
light_source { <-3, 5, -2> color rgb <1, 0, 0> }
light_source { <0, 5, -3> color rgb <0, 1, 0> }
light_source { <3, 5, -2> color rgb <0, 0, 1> }
plane { y, 0 pigment { color rgb 1 } }
sphere { <0, 0.7, 0>, 0.7 pigment { color rgb <1, 0.8, 0.6> } }
