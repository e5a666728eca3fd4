// phong highlights: phong_size 5, the default 40, 60, 300 (the large-size cutoff applies from 60).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.5 } }
sphere { <-1.8, 0.55, 0>, 0.55 pigment { color rgb <0.8, 0.2, 0.2> } finish { phong 0.9 phong_size 5 } }
sphere { <-0.6, 0.55, 0>, 0.55 pigment { color rgb <0.8, 0.2, 0.2> } finish { phong 0.9 } }
sphere { <0.6, 0.55, 0>, 0.55 pigment { color rgb <0.8, 0.2, 0.2> } finish { phong 0.9 phong_size 60 } }
sphere { <1.8, 0.55, 0>, 0.55 pigment { color rgb <0.8, 0.2, 0.2> } finish { phong 1 phong_size 300 } }
