// A shadowless light casts no shadows and makes no highlights; a normal light does both.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 5, -4> color rgb <1, 0.6, 0.4> shadowless }
light_source { <4, 6, -3> color rgb <0.4, 0.6, 1> }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { <0, 0.8, 0>, 0.8 pigment { color rgb 0.9 } finish { phong 0.8 specular 0.5 } }
