// inverse: the camera inside an inverted sphere (a room), and an inverted sphere in a difference-like intersection.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -3> look_at <0, 0.8, 0> angle 60 }
light_source { <-1.5, 3, -2> color rgb 1 }
sphere { <0, 1, 0>, 5 inverse pigment { color rgb <0.7, 0.8, 0.9> } }
plane { y, 0 pigment { color rgb 0.8 } }
intersection {
  box { <-1.5, 0, -0.5>, <1.5, 1.2, 0.5> }
  sphere { <0, 1.2, -0.5>, 0.8 inverse }
  pigment { color rgb <0.9, 0.5, 0.3> }
}
