// max_trace_level 1: only primary rays; every reflected and refracted ray returns black.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 1 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } finish { reflection 0.3 } }
sphere { <-1, 0.8, 0>, 0.8 pigment { color rgb 0.2 } finish { reflection 0.9 } }
sphere { <1.1, 0.7, 0>, 0.7 pigment { color rgbf <1, 1, 1, 0.9> } interior { ior 1.5 } }
