// onion, radial (default map), leopard, and pigment_map entries that are patterns themselves.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-5, 9, -7> color rgb 1 }
plane { y, 0 pigment { onion color_map { [0 rgb <0.8, 0.7, 0.6>] [0.5 rgb 0.3] [1 rgb <0.8, 0.7, 0.6>] } scale 1.3 } }
sphere { <-2.2, 0.8, 0>, 0.8 pigment { radial frequency 6 rotate x*90 } }
sphere { <0, 0.8, 0>, 0.8 pigment { leopard color_map { [0 rgb <1, 0.8, 0.3>] [0.3 rgb <0.3, 0.15, 0>] } scale 0.12 } }
sphere { <2.2, 0.8, 0>, 0.8 pigment { gradient y pigment_map { [0.3 checker color rgb 1 color rgb <1, 0, 0> scale 0.2] [0.7 bozo scale 0.1] } scale 1.6 translate y*0 } }
box { <-1, 1.8, 1>, <1, 3.4, 1.6> pigment { radial pigment_map { [0 color rgb <0, 0.4, 1>] [0.5 onion scale 0.2] [1 color rgb <0, 0.4, 1>] } frequency 3 rotate x*90 } }
