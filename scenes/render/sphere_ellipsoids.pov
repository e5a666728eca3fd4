// Spheres scaled non-uniformly and rotated: ellipsoids.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { 0, 1 scale <1, 0.4, 0.6> rotate <0, 0, 30> translate <-1.5, 0.8, 0> pigment { color rgb <0.9, 0.3, 0.2> } }
sphere { 0, 1 scale <0.5, 1.2, 0.5> rotate <30, 20, 0> translate <0.3, 1.2, 0.5> pigment { color rgb <0.3, 0.8, 0.3> } }
sphere { <0, 0, 0>, 0.5 scale <2, 1, 0.7> rotate y*45 translate <1.6, 0.5, -0.8> pigment { color rgb <0.2, 0.4, 0.9> } }
