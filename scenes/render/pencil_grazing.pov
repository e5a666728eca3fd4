// Rays near silhouettes and at grazing incidence: the limb of a large sphere, a plane seen up
// to its horizon, a thin cylinder and a small ball between larger ones (a corner-ray test
// would miss it); pencils must split or trace exactly there.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.6, -6> look_at <0, 0.4, 0> angle 60 }
light_source { <5, 8, -4> color rgb 1 }
light_source { <-6, 2, -3> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.45> }
plane { y, 0 pigment { checker color rgb 0.85, color rgb 0.35 scale 0.5 } }
sphere { <2.5, 2.2, 3>, 2.2 pigment { color rgb <0.7, 0.5, 0.3> } finish { phong 0.4 } }
cylinder { <-3, 0.05, 2>, <-1, 2, 2.5>, 0.03 pigment { color rgb <0.2, 0.6, 0.9> } }
sphere { <-0.6, 0.5, 0.5>, 0.45 pigment { color rgb 0.8 } finish { specular 0.5 roughness 0.01 } }
sphere { <0.35, 0.5, 0.5>, 0.45 pigment { color rgb 0.8 } finish { specular 0.5 roughness 0.01 } }
sphere { <-0.12, 0.62, 0.1>, 0.02 pigment { color rgb <1, 0.1, 0.1> } }
