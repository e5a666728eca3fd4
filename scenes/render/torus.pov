// torus: transformed, with shadows and reflection on it; sturm; in CSG (inside test), scaled unevenly.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.3, 0> angle 45 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <5, 3, -2> color rgb 0.4 }
plane { y, -0.6 pigment { checker color rgb 0.9, color rgb 0.3 } }
torus { 1, 0.35 pigment { color rgb <0.8, 0.4, 0.2> } finish { phong 0.6 reflection 0.15 } rotate <30, 20, 0> translate 0.3*y }
torus { 0.5, 0.15 sturm pigment { color rgb <0.2, 0.5, 0.9> } rotate 90*x translate <1.7, 0.2, 0.5> }
difference { torus { 0.6, 0.3 } box { <-1, 0, -1>, <1, 1, 1> } pigment { color rgb <0.3, 0.8, 0.3> } scale <1, 1.5, 1> translate <-1.8, 0, 0.6> }
