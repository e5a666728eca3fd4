// camera: a wide angle with right set to the image's aspect.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { right x*4/3 location <0, 1.5, -3> look_at <0, 0.5, 0> angle 100 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.4 } }
sphere { <0, 0.7, 0>, 0.7 pigment { color rgb <0.9, 0.3, 0.2> } }
sphere { <-2, 0.5, 0.5>, 0.5 pigment { color rgb <0.3, 0.8, 0.3> } }
sphere { <2, 0.5, 0.5>, 0.5 pigment { color rgb <0.2, 0.4, 0.9> } }
