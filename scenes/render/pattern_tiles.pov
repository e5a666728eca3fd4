// brick (default colours, brick_size and mortar, pigments as its items) and hexagon (three
// colours, scaled and rotated).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-5, 9, -7> color rgb 1 }
plane { y, 0 pigment { hexagon color rgb <0.9, 0.8, 0.2> color rgb <0.2, 0.5, 0.8> color rgb 0.9 scale 0.5 rotate y*20 } }
box { <-3, 0, -0.5>, <-0.3, 2.5, 0.5> pigment { brick scale 0.08 } }
box { <0.3, 0, -0.5>, <3, 2.5, 0.5> pigment { brick pigment { granite scale 0.5 } pigment { color rgb <0.7, 0.2, 0.1> } brick_size <1, 0.4, 0.6> mortar 0.06 rotate y*30 } }
sphere { <0, 3.2, 1>, 0.7 pigment { hexagon scale 0.15 rotate x*70 } }
