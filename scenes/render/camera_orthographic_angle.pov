// orthographic camera with an angle: the view covers what a perspective camera with that angle
// would at the look_at distance (POV-Ray scales right and up by |look_at - location| / |direction|).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <1, 3, -6> look_at <0, 0.5, 0> angle 40 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.3 } finish { diffuse 0.8 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.8, 0.3, 0.2> } finish { phong 0.5 reflection 0.2 } }
box { <1.2, 0, -1>, <2, 0.8, -0.2> pigment { color rgb <0.2, 0.5, 0.8> } }
