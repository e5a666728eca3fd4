// Spotlights: radius/falloff edge, tightness, and a default-parameter spot.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0, 0> angle 55 }
light_source { <-2, 4, -1> color rgb <1, 0.9, 0.8> spotlight point_at <-1.5, 0, 0> radius 10 falloff 20 }
light_source { <2, 5, 0> color rgb <0.8, 0.9, 1> spotlight point_at <1.5, 0, 0.5> radius 15 falloff 25 tightness 20 }
light_source { <0, 6, 3> color rgb 0.5 spotlight point_at <0, 0, 2> }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { <-1.5, 0.4, 0>, 0.4 pigment { color rgb <0.9, 0.4, 0.3> } }
