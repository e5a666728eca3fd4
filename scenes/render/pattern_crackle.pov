// crackle: default form, form and metric variants, offset, solid (noise per cell), turbulence.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-5, 9, -7> color rgb 1 }
plane { y, 0 pigment { crackle color_map { [0 rgb 0] [0.05 rgb 0.2] [0.2 rgb <0.9, 0.8, 0.6>] [1 rgb 1] } scale 0.6 } }
sphere { <-2.2, 0.8, 0>, 0.8 pigment { crackle form <1, 0, 0> color_map { [0 rgb <0, 0, 0.3>] [1 rgb <1, 1, 0.5>] } scale 0.3 } }
sphere { <0, 0.8, 0>, 0.8 pigment { crackle metric 1 offset 0.2 color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.2>] } scale 0.25 } }
sphere { <2.2, 0.8, 0>, 0.8 pigment { crackle solid color_map { [0 rgb <0.2, 0.6, 0.2>] [1 rgb <0.9, 0.3, 0.7>] } scale 0.2 } }
sphere { <-1.2, 2.6, 1.5>, 0.6 pigment { crackle form <-1, 1, 0.2> metric 3 turbulence 0.3 scale 0.3 } }
sphere { <1.2, 2.6, 1.5>, 0.6 pigment { crackle form <0, 1, -1> color_map { [0 rgb 1] [0.3 rgb <0.3, 0, 0>] } scale 0.25 translate <-5.5, 3.2, -2.1> } }
