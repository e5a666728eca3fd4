// sky_sphere without #version (POV-Ray 3.7 layers it the 3.6 way: filter and transmit multiply
// through the layers before the background).
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -6> look_at <0, 1.6, 0> angle 70 }
background { rgb <0, 0.3, 0> }
sky_sphere {
  pigment { gradient y color_map { [0 rgbf <1, 0.9, 0.7, 0.5>] [1 rgbt <0.2, 0.4, 0.9, 0.3>] } }
  pigment { gradient x color_map { [0 rgbt <1, 1, 1, 0.5>] [1 rgbf <1, 0.2, 0.2, 0.7>] } scale 0.5 }
}
