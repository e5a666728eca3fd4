// quadric {}: an ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 - 1, and one moved by transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.7, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
quadric { <1, 4, 2>, <0, 0, 0>, <0, 0, 0>, -1 translate <-1.2, 0.6, 0> pigment { color rgb <0.9, 0.3, 0.2> } }
quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -0.49 scale <1, 1.6, 1> rotate z*-25 translate <1.2, 0.9, 0.3> pigment { color rgb <0.2, 0.4, 0.9> } }
