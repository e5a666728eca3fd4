// Cones with radius 0 at one end (a point), base at the bottom and at the top.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
cone { <-1.6, 0, 0>, 0.7, <-1.6, 1.6, 0>, 0 pigment { color rgb <0.9, 0.3, 0.2> } }
cone { <0, 0.1, 0.5>, 0, <0, 1.5, 0.5>, 0.6 pigment { color rgb <0.3, 0.8, 0.3> } }
cone { <1.6, 1.2, -0.8>, 0.5, <1.6, 0.1, -0.8>, 0 open pigment { color rgb <0.2, 0.4, 0.9> } }
