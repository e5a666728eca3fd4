// layered textures with reflection, refraction and conserve_energy: each layer reflects by its
// own finish with the weight the layers above leave it; the transmitted part (refracted by the
// top layer's normal) is filtered by every layer; a reflective top layer over a glass base.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-5, 9, -7> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.1 } }
sphere { <-2.2, 0.8, 0>, 0.8
  texture { pigment { color rgb <0.8, 0.2, 0.1> } finish { reflection 0.3 } }
  texture { pigment { bozo color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbt <1, 1, 1, 0.6>] [1 rgb <0.1, 0.1, 0.3>] } scale 0.25 } finish { reflection { 0.1 0.5 } } }
}
sphere { <0, 0.8, 0>, 0.8
  texture { pigment { color rgbf <0.9, 1, 0.9, 0.9> } finish { reflection 0.1 } }
  texture { pigment { gradient y color_map { [0 rgbt <1, 1, 1, 0.95>] [1 rgbf <1, 0.6, 0.6, 0.8>] } scale 1.6 translate -0.8*y } finish { reflection { 0.05 0.4 fresnel } conserve_energy phong 0.6 } }
  interior { ior 1.5 }
}
sphere { <2.2, 0.8, 0>, 0.8
  texture { pigment { color rgb <0.2, 0.5, 0.2> } finish { reflection { 0.6 metallic } } }
  texture { pigment { color rgbt <0.9, 0.8, 0.3, 0.7> } finish { reflection 0.2 } }
  texture { pigment { color rgbt <1, 1, 1, 0.9> } finish { reflection { 0.1 exponent 0.7 } } }
}
