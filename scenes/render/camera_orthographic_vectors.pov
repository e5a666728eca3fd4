// orthographic camera with right and up given (and no angle): they are the view's size as given.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
light_source { <-5, 8, -6> color rgb 1 }
sphere { <0, 0, 0>, 2 pigment { color rgb <0.8, 0.3, 0.2> } finish { phong 0.5 } }
sphere { <2.5, 1.5, 1>, 1 pigment { color rgb <0.2, 0.8, 0.3> } }
