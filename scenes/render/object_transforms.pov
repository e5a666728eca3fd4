// object { Id } with transforms applied on top of the declaration's own, and texture overrides.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.7, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
#declare Peg = union {
  cylinder { <0, 0, 0>, <0, 1, 0>, 0.2 }
  sphere { <0, 1, 0>, 0.35 }
  translate x*0.2
}
#declare RedPeg = object { Peg pigment { color rgb <0.9, 0.3, 0.2> } }
object { RedPeg translate <-1.8, 0, 0> }
object { Peg scale <1, 1.5, 1> rotate z*20 translate <-0.5, 0, 0.3> pigment { color rgb <0.3, 0.8, 0.3> } }
object { RedPeg rotate x*-90 translate <0.6, 0.3, -0.5> }
object { Peg scale 0.6 rotate <0, 45, -30> translate <1.8, 0.2, -1> pigment { color rgb <0.2, 0.4, 0.9> } }
