// background with filter and transmit (no alpha output: rgb*(1-transmit)), seen directly and through glass.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgbft <0.4, 0.7, 0.9, 0.5, 0.4> }
sphere { <-1, 0.8, 0>, 0.8 pigment { color rgbf <1, 0.8, 0.8, 0.8> } interior { ior 1.3 } }
sphere { <1, 0.8, 0>, 0.6 pigment { color rgb 0.3 } finish { reflection 0.8 } }
