// assumed_gamma 2.2: colours are decoded with gamma 2.2 into the working space.
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 0.8 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } }
sphere { <-1.2, 0.7, 0>, 0.7 pigment { color rgb <0.9, 0.5, 0.3> } finish { phong 0.6 } }
sphere { <0.6, 0.6, 0>, 0.6 pigment { color rgbf <0.5, 0.9, 0.6, 0.6> } }
sphere { <1.8, 0.4, -0.5>, 0.4 pigment { color srgb <0.8, 0.3, 0.7> } }
