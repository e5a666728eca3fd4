// pattern normals: the slope of granite, marble, gradient, crackle and bozo (sampled
// `accuracy` apart), through a slope_map, with turbulence and no_bump_scale under a scale.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0.8, 0> angle 60 }
light_source { <-5, 9, -7> color rgb 1 }
light_source { <5, 5, -6> color rgb 0.3 }
plane { y, 0 pigment { color rgb 0.75 } normal { gradient x 0.8 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.5 } }
sphere { <-2.4, 0.8, 0>, 0.8 pigment { color rgb <0.9, 0.4, 0.3> } finish { phong 0.5 } normal { granite 0.6 scale 0.6 } }
sphere { <0, 0.8, 0>, 0.8 pigment { color rgb <0.4, 0.9, 0.4> } normal { marble 1 turbulence 0.5 scale 0.5 accuracy 0.01 } }
sphere { <2.4, 0.8, 0>, 0.8 pigment { color rgb <0.4, 0.5, 0.9> } finish { specular 0.6 } normal { crackle 1.5 scale 0.3 } }
sphere { <-1.2, 2.4, 1.6>, 0.6 pigment { color rgb 0.8 } normal { bozo 1 scale <0.1, 0.3, 0.1> no_bump_scale } }
sphere { <1.2, 2.4, 1.6>, 0.6 pigment { color rgb 0.8 } normal { bozo 1 scale <0.1, 0.3, 0.1> } }
