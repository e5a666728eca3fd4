// Shadows through filtering and transmitting objects: coloured shadows, several layers.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -6> look_at <0, 0.3, 0> angle 50 }
light_source { <0, 6, -2> color rgb 1 }
plane { y, 0 pigment { color rgb 0.9 } }
sphere { <-1.5, 0.6, 0>, 0.5 pigment { color rgbf <1, 0.2, 0.2, 0.8> } }
sphere { <0, 0.6, 0>, 0.5 pigment { color rgbt <0.2, 0.2, 1, 0.7> } }
box { <1, 0.3, -0.5>, <2, 0.4, 0.5> pigment { color rgbft <0.2, 1, 0.2, 0.5, 0.3> } }
box { <1.2, 0.8, -0.3>, <1.8, 0.9, 0.3> pigment { color rgbf <1, 1, 0.2, 0.9> } }
