// Planes: a floor, a tilted wall, a plane with a distance along its normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 60 }
light_source { <-4, 6, -7> color rgb 1 }
plane { y, -0.2 pigment { color rgb <0.8, 0.8, 0.6> } }
plane { <1, 0, -1>, -3 pigment { color rgb <0.4, 0.6, 0.9> } }
plane { -z, -4 pigment { color rgb <0.9, 0.5, 0.4> } }
sphere { <0, 0.6, 0>, 0.8 pigment { color rgb 0.9 } }
