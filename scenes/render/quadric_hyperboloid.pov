// quadric {}: a hyperboloid of one sheet, clipped to a slab by intersection.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
intersection {
  quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.15 }
  box { <-2, -0.8, -2>, <2, 0.8, 2> }
  pigment { color rgb <0.9, 0.6, 0.2> }
  translate <-0.9, 0.8, 0>
}
intersection {
  quadric { <-1, 1, -1>, <0, 0, 0>, <0, 0, 0>, -0.1 }
  sphere { 0, 0.9 }
  pigment { color rgb <0.3, 0.5, 0.9> }
  translate <1.3, 1, -0.5>
}
