// Several lights of different kinds and strengths, over several objects.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 6, -4> color rgb 0.5 }
light_source { <4, 4, -5> color rgb <0.5, 0.4, 0.3> }
light_source { <0, 8, 2> color rgb 0.4 spotlight point_at <0, 0, 0> radius 20 falloff 30 }
light_source { <2, 3, -1> color rgb 0.3 parallel point_at <0, 0, 0> }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { <-1.2, 0.6, 0>, 0.6 pigment { color rgb <0.9, 0.4, 0.3> } finish { phong 0.5 } }
box { <0.4, 0, -0.4>, <1.4, 1, 0.6> rotate y*20 pigment { color rgb <0.3, 0.6, 0.9> } }
