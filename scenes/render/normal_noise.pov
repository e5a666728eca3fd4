// normal perturbation by the normal-only noise patterns: bumps, dents and wrinkles (DNoise),
// with amounts written after the pattern and as bump_size, scaled, on spheres and the floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-5, 9, -7> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
plane { y, 0 pigment { color rgb <0.8, 0.75, 0.7> } normal { bumps 0.4 scale 0.3 } }
sphere { <-2.2, 0.8, 0>, 0.8 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 phong_size 30 } normal { bumps 0.8 scale 0.15 } }
sphere { <0, 0.8, 0>, 0.8 pigment { color rgb <0.3, 0.8, 0.3> } finish { specular 0.5 roughness 0.02 } normal { dents bump_size 1.5 scale 0.3 } }
sphere { <2.2, 0.8, 0>, 0.8 pigment { color rgb <0.3, 0.4, 0.9> } finish { phong 0.8 } normal { wrinkles 0.7 scale 0.4 translate <-1.3, 0.2, 3.1> } }
