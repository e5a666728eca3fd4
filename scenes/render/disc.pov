// disc: with and without a hole, tilted and scaled, casting shadows, and in CSG (its inside is
// the side away from its normal).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.5, 0> angle 50 }
light_source { <-4, 7, -5> color rgb 1 }
plane { y, -0.01 pigment { checker color rgb 0.9, color rgb 0.4 } }
disc { <0, 1, 0>, <0.2, 1, -0.6>, 1, 0.4 pigment { color rgb <0.9, 0.5, 0.2> } finish { phong 0.5 } }
disc { <0, 0, 0>, z, 0.6 pigment { color rgb <0.2, 0.6, 0.9> } scale <1, 2, 1> rotate 30*y translate <1.8, 0.2, 0.5> }
intersection { sphere { 0, 0.7 } disc { 0, <1, 1, 0>, 2 } pigment { color rgb <0.3, 0.8, 0.3> } translate <-1.8, 0.7, 0.4> }
