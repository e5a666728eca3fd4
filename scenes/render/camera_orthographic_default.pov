// orthographic camera with neither angle nor right/up: sized from the default direction and the
// look_at distance; transformed after sizing.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 2, -10> look_at <0, 0, 0> rotate 10*y }
light_source { <-5, 8, -6> color rgb 1 }
sphere { <0, 0, 0>, 2 pigment { color rgb <0.8, 0.3, 0.2> } finish { phong 0.5 } }
plane { y, -2 pigment { checker color rgb 1, color rgb 0 } }
