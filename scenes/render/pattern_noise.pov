// noise patterns: bozo (POV-Ray's default map), spotted, granite, and bozo with each
// noise_generator, scaled and translated (negative lattice cells).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-5, 9, -7> color rgb 1 }
plane { y, 0 pigment { granite color_map { [0 rgb 0.1] [0.6 rgb 0.9] } scale 2 } }
sphere { <-2.2, 0.8, 0>, 0.8 pigment { bozo scale 0.3 } }
sphere { <0, 0.8, 0>, 0.8 pigment { spotted color_map { [0 rgb <0.2, 0.1, 0.05>] [1 rgb <1, 0.9, 0.6>] } scale 0.15 translate <-3.3, 1.7, 2.1> } }
sphere { <2.2, 0.8, 0>, 0.8 pigment { granite color_map { [0 rgb <0.9, 0.9, 1>] [0.4 rgb <0.3, 0.2, 0.5>] [1 rgb 0] } scale 1.5 } }
sphere { <-2.2, 2.6, 1.5>, 0.6 pigment { bozo noise_generator 1 color_map { [0 rgb 0] [1 rgb 1] } scale 0.2 } }
sphere { <0, 2.6, 1.5>, 0.6 pigment { bozo noise_generator 2 color_map { [0 rgb 0] [1 rgb 1] } scale 0.2 } }
sphere { <2.2, 2.6, 1.5>, 0.6 pigment { bozo noise_generator 3 color_map { [0 rgb 0] [1 rgb 1] } scale 0.2 } }
