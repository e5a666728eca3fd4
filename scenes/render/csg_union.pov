// union: overlapping parts keep their internal surfaces; a texture on the union and one on a child.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.7, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
union {
  sphere { <-0.4, 0.8, 0>, 0.8 }
  box { <-0.1, 0, -0.6>, <1.5, 1.2, 0.6> pigment { color rgb <0.3, 0.5, 0.9> } }
  cylinder { <-2, 0.3, -0.8>, <-2, 1.8, -0.8>, 0.3 }
  pigment { color rgb <0.9, 0.4, 0.2> }
  translate x*0.3
}
