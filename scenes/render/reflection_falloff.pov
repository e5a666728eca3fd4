// reflection { min max falloff }: variable reflection that grows towards grazing angles.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } finish { reflection { 0.05, 0.9 falloff 3 } } }
sphere { <-1, 0.8, 0>, 0.8 pigment { color rgb 0.3 } finish { reflection { 0, 1 falloff 1 } } }
sphere { <1.1, 0.6, -0.5>, 0.6 pigment { color rgb <0.2, 0.4, 0.8> } finish { reflection { rgb <0.1, 0, 0>, rgb <0.9, 0.7, 0.3> falloff 2 } } }
