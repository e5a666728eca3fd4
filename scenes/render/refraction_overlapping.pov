// Overlapping (not nested) transparent objects with different ior: the interior stack.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 2, -6> look_at <0, 0.7, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 scale 0.5 } }
sphere { <-0.5, 0.9, 0>, 0.9 pigment { color rgbf <1, 0.9, 0.9, 0.95> } interior { ior 1.5 } }
sphere { <0.5, 0.9, -0.2>, 0.9 pigment { color rgbf <0.9, 0.9, 1, 0.95> } interior { ior 1.2 } }
