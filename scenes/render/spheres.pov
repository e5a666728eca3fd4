// Spheres: centres, radii, a floor to catch their shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { <-1.6, 0.7, 0>, 0.7 pigment { color rgb <0.9, 0.3, 0.2> } }
sphere { <0, 1, 0.5>, 1 pigment { color rgb <0.3, 0.8, 0.3> } }
sphere { <1.6, 0.4, -0.8>, 0.4 pigment { color rgb <0.2, 0.4, 0.9> } }
