// No #version and no assumed_gamma: language 3.62 (legacy attenuation 1-(f*max+t)), no gamma handling.
global_settings { max_trace_level 5 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } }
sphere { <-1.4, 0.7, 0>, 0.7 pigment { color rgbf <0.9, 0.5, 0.3, 0.5> } }
sphere { <0, 0.7, 0>, 0.6 pigment { color rgbt <0.3, 0.9, 0.5, 0.4> } }
sphere { <1.4, 0.7, 0>, 0.6 pigment { color rgbft <0.3, 0.4, 0.9, 0.3, 0.3> } finish { phong 0.6 } }
