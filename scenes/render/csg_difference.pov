// difference: a box with a spherical bite and a drilled hole; the cut faces take the cutter's texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1, 2.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
difference {
  box { <-1, 0, -1>, <1, 1.4, 1> pigment { color rgb <0.9, 0.8, 0.4> } }
  sphere { <1, 1.4, -1>, 0.9 pigment { color rgb <0.9, 0.2, 0.2> } }
  cylinder { <-0.4, 0.7, -2>, <-0.4, 0.7, 2>, 0.3 pigment { color rgb <0.2, 0.3, 0.9> } }
  rotate y*-20
}
