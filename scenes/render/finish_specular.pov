// specular with roughness 0.2, the default 0.05, 0.005.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <5, 3, -6> color rgb 0.4 }
plane { y, 0 pigment { color rgb 0.5 } finish { specular 0.3 roughness 0.1 } }
sphere { <-1.4, 0.6, 0>, 0.6 pigment { color rgb <0.2, 0.3, 0.8> } finish { specular 0.8 roughness 0.2 } }
sphere { <0, 0.6, 0>, 0.6 pigment { color rgb <0.2, 0.3, 0.8> } finish { specular 0.8 } }
sphere { <1.4, 0.6, 0>, 0.6 pigment { color rgb <0.2, 0.3, 0.8> } finish { specular 1 roughness 0.005 } }
