// A single point light close to the objects: shadows and the n.L falloff.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <1.5, 2.5, -1.5> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { <-0.5, 0.6, 0.3>, 0.6 pigment { color rgb <0.9, 0.8, 0.7> } }
box { <0.6, 0, 0.6>, <1.2, 0.5, 1.2> pigment { color rgb <0.6, 0.7, 0.9> } }
