// Axis-aligned boxes, corners given in either order.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 3, -6> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
box { <-2.2, 0, -0.5>, <-1.2, 1, 0.5> pigment { color rgb <0.9, 0.3, 0.2> } }
box { <0.5, 1.5, 1>, <-0.5, 0, 0> pigment { color rgb <0.3, 0.8, 0.3> } }
box { <1, 0, -1.5>, <2.2, 0.4, -0.5> pigment { color rgb <0.2, 0.4, 0.9> } }
