// An orthographic camera whose image plane crosses a glass ball: the rays that start inside
// the ball refract on leaving it, the others on entering it (each ray's own container state).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -1> look_at <0, 0, 1> right x * 4 up y * 3 }
light_source { <-3, 4, -5> color rgb 1 }
sphere { <0.8, 0, -1>, 1.2 pigment { color rgbf <1, 1, 1, 0.95> } interior { ior 1.4 } }
plane { -z, -3 pigment { checker color rgb 1 color rgb 0.1 scale 0.5 } finish { ambient 0.6 } }
