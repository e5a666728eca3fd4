// sky_sphere: two layered pigments (the upper one partly transmitting), rotated, with emission,
// over a background colour, seen directly and in a mirror ball.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -6> look_at <0, 1.6, 0> angle 70 }
light_source { <-5, 9, -7> color rgb 1 }
background { rgb <0.2, 0, 0> }
sky_sphere {
  pigment { gradient y color_map { [0 rgb <1, 0.9, 0.7>] [0.4 rgb <0.2, 0.4, 0.9>] [1 rgb <0, 0.1, 0.4>] } }
  pigment { bozo color_map { [0.5 rgbt <1, 1, 1, 1>] [0.8 rgbt <1, 1, 1, 0.2>] } scale <0.3, 0.1, 0.3> }
  rotate x*-10
  emission rgb <1, 0.95, 0.9>
}
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.3 } }
sphere { <1.5, 1, 0>, 1 pigment { rgb 0.1 } finish { reflection 0.8 } }
sphere { <-1.5, 0.8, 0>, 0.8 pigment { rgbf <1, 0.6, 0.6, 0.8> } }
