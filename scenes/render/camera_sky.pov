// camera: a tilted sky vector rolls the view.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> sky <0.4, 1, 0> look_at <0, 0.5, 0> angle 55 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.4 } }
sphere { <0, 0.7, 0>, 0.7 pigment { color rgb <0.9, 0.3, 0.2> } }
box { <0.8, 0, 0.5>, <1.6, 0.8, 1.3> pigment { color rgb <0.3, 0.5, 0.9> } }
