// conserve_energy: a reflective glass sphere's transmission drops by the reflected amount.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } }
sphere { <-1.1, 0.8, 0>, 0.8
  pigment { color rgbf <1, 1, 1, 0.9> }
  finish { reflection { 0.1, 1 fresnel } conserve_energy }
  interior { ior 1.5 }
}
sphere { <1.1, 0.7, 0>, 0.7
  pigment { color rgbt <0.8, 0.9, 1, 0.8> }
  finish { reflection 0.4 conserve_energy }
}
