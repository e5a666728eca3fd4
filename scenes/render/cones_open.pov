// Open cones: inner surfaces through the open ends.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
cone { <-1.6, 0, 0>, 0.7, <-1.6, 1.2, 0>, 0.4 open pigment { color rgb <0.9, 0.3, 0.2> } }
cone { <0, 0, 0.5>, 0.3, <0, 1.3, 0.5>, 0.8 open pigment { color rgb <0.3, 0.8, 0.3> } }
cone { <1.3, 0.5, -1.2>, 0.5, <2, 0.6, 0>, 0.2 open pigment { color rgb <0.2, 0.4, 0.9> } }
