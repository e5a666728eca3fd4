// metallic highlights take the pigment's colour (phong and specular, metallic 0.5 and 1).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <4, 2, -5> color rgb 0.6 }
plane { y, 0 pigment { color rgb 0.5 } }
sphere { <-1.8, 0.55, 0>, 0.55 pigment { color rgb <0.9, 0.7, 0.2> } finish { phong 1 phong_size 20 } }
sphere { <-0.6, 0.55, 0>, 0.55 pigment { color rgb <0.9, 0.7, 0.2> } finish { phong 1 phong_size 20 metallic } }
sphere { <0.6, 0.55, 0>, 0.55 pigment { color rgb <0.9, 0.7, 0.2> } finish { specular 1 roughness 0.02 metallic 0.5 } }
sphere { <1.8, 0.55, 0>, 0.55 pigment { color rgb <0.2, 0.7, 0.9> } finish { specular 0.9 roughness 0.1 phong 0.5 metallic 1 } }
