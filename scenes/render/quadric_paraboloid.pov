// quadric {}: a paraboloid y = x^2 + z^2 inside an intersection (POV-Ray issue 128 territory).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.7, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
intersection {
  quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0 }
  plane { y, 1.2 }
  pigment { color rgb <0.3, 0.8, 0.4> }
  translate <-1, 0.05, 0>
}
intersection {
  quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0 }
  box { <-1, 0, -1>, <1, 1, 1> }
  pigment { color rgb <0.9, 0.4, 0.2> }
  rotate z*30
  translate <1.3, 0.4, -0.5>
}
