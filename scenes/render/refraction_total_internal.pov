// Total internal reflection: a dense prism-like box and a high-ior ball seen at grazing angles.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 2, -6> look_at <0, 0.7, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 scale 0.5 } }
box { -0.6, 0.6 rotate <0, 45, 35> translate <-1.1, 0.9, 0> pigment { color rgbf <1, 1, 1, 0.97> } interior { ior 2.4 } }
sphere { <1.1, 0.8, 0>, 0.8 pigment { color rgbf <1, 1, 1, 0.97> } interior { ior 2.0 } }
