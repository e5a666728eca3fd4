// Combination: glass, chrome and diffuse objects over a reflective checker floor, a spotlight and a point light.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 2.2, -6.5> look_at <0, 0.9, 0> angle 48 }
light_source { <-6, 9, -7> color rgb 0.9 }
light_source { <5, 7, -3> color rgb <1, 0.95, 0.85> * 0.6 spotlight point_at <0, 0.8, 0> radius 18 falloff 30 tightness 5 }
background { color rgb <0.55, 0.7, 0.9> }
plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.15 scale 0.75 } finish { ambient 0.08 diffuse 0.75 reflection 0.08 } }
sphere { <0, 1, 0>, 1 pigment { color rgbf <0.97, 0.99, 0.98, 0.92> } finish { specular 1 roughness 0.001 reflection { 0.05, 1 fresnel } conserve_energy } interior { ior 1.5 } }
sphere { <-2.2, 0.7, 0.6>, 0.7 pigment { color rgb <0.6, 0.6, 0.65> } finish { ambient 0 diffuse 0.1 reflection { 0.8 metallic } specular 0.8 roughness 0.01 metallic } }
sphere { <2.1, 0.6, 0.4>, 0.6 pigment { color rgb <0.8, 0.25, 0.2> } finish { phong 0.6 phong_size 60 } }
