// Total internal reflection boundaries: a diamond-index ball and a glass slab seen at angles
// where some rays of a pencil are reflected inside and their neighbours leave.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 2, -5> look_at <0, 0.7, 0> angle 50 }
light_source { <-4, 7, -5> color rgb 1 }
background { color rgb <0.5, 0.6, 0.75> }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.3 scale 0.5 } }
sphere { <-1, 0.8, 0>, 0.75 pigment { color rgbf <1, 1, 1, 0.9> } interior { ior 2.4 } }
box { <-0.5, 0, -0.15>, <0.5, 1.6, 0.15> rotate <0, 35, 10> translate <1.2, 0.02, 0.3>
      pigment { color rgbf <0.9, 1, 0.95, 0.9> } interior { ior 1.5 } }
