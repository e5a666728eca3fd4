// Combination: a glass merge holding an opaque checkered difference, an inverse clip, spot and parallel lights.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0.5, 2.2, -5.5> look_at <0, 0.8, 0> angle 50 }
light_source { <-3, 6, -4> color rgb 0.8 spotlight point_at <0, 0.8, 0> radius 20 falloff 35 }
light_source { <3, 4, -2> color rgb <0.4, 0.4, 0.5> parallel point_at <0, 0, 0> }
background { color rgb <0.5, 0.6, 0.7> }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.3 scale 0.6 } finish { reflection { 0, 0.3 falloff 2 } } }
merge {
  sphere { <0, 1, 0>, 0.9 }
  box { <-1.2, 0.05, -0.6>, <1.2, 0.6, 0.6> }
  pigment { color rgbf <0.95, 1, 0.95, 0.9> }
  finish { specular 0.6 roughness 0.01 reflection { 0.02, 0.5 fresnel } }
  interior { ior 1.45 }
}
difference {
  cylinder { <0, 0.7, -0.3>, <0, 0.7, 0.3>, 0.4 }
  cylinder { <0, 0.7, -0.4>, <0, 0.7, 0.4>, 0.2 }
  pigment { checker color rgb <0.9, 0.2, 0.2> color rgb 0.9 scale 0.15 }
  finish { phong 0.4 }
  rotate y*30 translate y*0.3
}
sphere { <-2, 0.6, 0.5>, 0.6
  clipped_by { sphere { <-2.3, 0.9, 0.2>, 0.5 inverse } }
  pigment { color rgb <0.4, 0.6, 0.9> }
}
