// Boxes rotated and scaled.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
box { -0.5, 0.5 rotate <30, 40, 10> translate <-1.5, 0.8, 0> pigment { color rgb <0.9, 0.3, 0.2> } }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> scale <1, 1.5, 0.5> rotate y*30 translate <0.4, 0, 0.6> pigment { color rgb <0.3, 0.8, 0.3> } }
box { -0.4, 0.4 rotate z*45 rotate x*45 translate <1.6, 0.6, -0.8> pigment { color rgb <0.2, 0.4, 0.9> } }
