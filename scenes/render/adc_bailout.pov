// adc_bailout 0.3: weak reflections and refractions are cut off early (black).
#version 3.7;
global_settings { assumed_gamma 1.0 adc_bailout 0.3 max_trace_level 20 }
camera { location <0, 1.5, -4> look_at <0, 1, 0> angle 60 }
light_source { <0, 5, -3> color rgb 1 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } finish { reflection 0.2 } }
plane { x, -2 pigment { color rgb 0.1 } finish { reflection 0.6 } }
plane { -x, -2 pigment { color rgb 0.1 } finish { reflection 0.8 } }
sphere { <0, 0.8, 1>, 0.8 pigment { color rgbf <1, 1, 1, 0.5> } interior { ior 1.5 } }
