// torus seen edge-on and from inside its hole (the quartic's hard cases: grazing rays, four
// roots, the root elimination at a shadow ray's origin), Ferrari and Sturm side by side.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.15, -4> look_at <0, 0, 0> angle 50 }
light_source { <3, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
torus { 1.2, 0.2 pigment { color rgb <0.9, 0.6, 0.3> } finish { phong 0.8 phong_size 80 } translate -1.3*x }
torus { 1.2, 0.2 sturm pigment { color rgb <0.9, 0.6, 0.3> } finish { phong 0.8 phong_size 80 } translate 1.3*x }
torus { 0.8, 0.5 pigment { color rgb <0.4, 0.7, 0.9> } rotate 90*x translate <0, 0, 3> }
