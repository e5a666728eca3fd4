// intersection: a lens, and a rounded box (box and sphere).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.7, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
intersection {
  sphere { <0, 0, -0.5>, 1 }
  sphere { <0, 0, 0.5>, 1 }
  rotate y*60
  translate <-1.4, 0.9, 0>
  pigment { color rgb <0.3, 0.7, 0.4> }
}
intersection {
  box { -0.7, 0.7 }
  sphere { 0, 0.95 }
  rotate <20, 30, 0>
  translate <1.2, 0.9, 0>
  pigment { color rgb <0.9, 0.5, 0.2> }
}
