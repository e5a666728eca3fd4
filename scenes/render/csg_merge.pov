// merge of transparent parts: no internal surfaces (compare with the union on the right).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.7, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 } }
merge {
  sphere { <0, 0.8, 0>, 0.7 }
  sphere { <0.6, 0.8, 0>, 0.7 }
  pigment { color rgbt <0.9, 0.5, 0.3, 0.6> }
  translate x*-1.6
}
union {
  sphere { <0, 0.8, 0>, 0.7 }
  sphere { <0.6, 0.8, 0>, 0.7 }
  pigment { color rgbt <0.3, 0.5, 0.9, 0.6> }
  translate x*0.9
}
