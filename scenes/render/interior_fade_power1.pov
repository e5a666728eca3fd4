// interior fade_distance with fade_power 1: thick glass gets darker and tinted.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.7, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 scale 0.5 } }
sphere { <-1, 0.8, 0>, 0.8 pigment { color rgbf <1, 1, 1, 1> } interior { ior 1.4 fade_distance 0.5 fade_power 1 fade_color rgb <0.9, 0.4, 0.2> } }
box { <0.4, 0.05, -0.6>, <2, 1.2, 0.6> pigment { color rgbt <1, 1, 1, 0.9> } interior { ior 1.0 fade_distance 1 fade_power 1 } }
