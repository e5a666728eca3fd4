// checker pigments: default colours, scaled, rotated, on a sphere and a box.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 scale 0.7 rotate y*30 } }
sphere { <-1.4, 0.7, 0>, 0.7 pigment { checker scale 0.25 } }
box { <0.4, 0, -0.6>, <1.8, 1.2, 0.6> pigment { checker color rgb <0.9, 0.3, 0.2> color rgb <0.9, 0.9, 0.5> scale <0.3, 0.4, 0.5> rotate <20, 30, 10> } }
