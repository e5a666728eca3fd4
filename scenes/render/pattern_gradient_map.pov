// gradient pigments with color_map: several entries, filter/transmit entries over a checker,
// frequency, phase, the waves (ramp, triangle, sine, scallop, cubic, poly), old-style entries.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-5, 9, -7> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.2 } }
#declare Map = color_map { [0.0 rgb <1, 0.2, 0.1>] [0.3 rgb <1, 0.9, 0.2>] [0.6 rgbf <0.2, 0.5, 1, 0.6>] [1.0 rgbt <0.1, 0.8, 0.3, 0.5>] }
box { <-3.2, 0, -0.5>, <-1.8, 2.4, 0.5> pigment { gradient y color_map { Map } } }
box { <-1.6, 0, -0.5>, <-0.2, 2.4, 0.5> pigment { gradient y color_map { Map } triangle_wave frequency 2 phase 0.2 } }
box { <0.0, 0, -0.5>, <1.4, 2.4, 0.5> pigment { gradient <1, 1, 0> color_map { Map } sine_wave frequency 1.5 } }
box { <1.6, 0, -0.5>, <3.0, 2.4, 0.5> pigment { gradient y color_map { [0 0.5 color red 1 color blue 1] [0.5 1 color rgb 1 color rgb 0] } scallop_wave } }
sphere { <-1.5, 3.2, 1.5>, 0.7 pigment { gradient x color_map { Map } cubic_wave scale 0.5 } }
sphere { <1.5, 3.2, 1.5>, 0.7 pigment { gradient z colour_map { [0.2 rgb 0] [0.8 rgb <1, 0.6, 0.2>] } poly_wave 2.5 scale 0.4 rotate 30*y } }
