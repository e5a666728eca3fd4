// Negative scales (mirror images) of objects and of a checker pattern.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
#declare Wedge = intersection {
  box { <0, 0, 0>, <1, 1, 1> }
  plane { <1, 1, 0>, 1.1 }
  pigment { checker color rgb <0.9, 0.4, 0.2> color rgb 0.9 scale 0.25 }
}
object { Wedge translate <0.2, 0.05, -0.5> }
object { Wedge scale <-1, 1, 1> translate <-0.2, 0.05, -0.5> }
cone { <0, 0, 0>, 0.4, <0.3, 1, 0>, 0.1 scale <-1, 1, 1> translate <1.8, 0, 0> pigment { color rgb <0.3, 0.5, 0.9> } }
sphere { 0, 0.4 scale <1, -0.6, 1> translate <-1.8, 0.3, 0> pigment { color rgb <0.3, 0.8, 0.4> } }
