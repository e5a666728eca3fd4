// checker pigments on CSG: one texture on a difference, the pattern moves with the object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1, 2.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.7 } }
difference {
  box { <-1, 0, -1>, <1, 1.4, 1> }
  sphere { <0, 1.4, -1>, 0.9 }
  pigment { checker color rgb <0.2, 0.3, 0.8> color rgb 0.95 scale 0.35 }
  rotate y*-25
  translate x*-0.6
}
intersection {
  sphere { 0, 0.7 }
  cylinder { -x, x, 0.5 }
  pigment { checker color rgb <0.9, 0.4, 0.2> color rgb 0.1 scale 0.2 }
  rotate <0, 40, 20>
  translate <1.6, 0.6, -0.5>
}
