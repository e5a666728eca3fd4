// wood, marble and agate (their own use of turbulence) and turbulence as a warp of other
// patterns, with octaves, omega and lambda; default maps of wood, marble and agate.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-5, 9, -7> color rgb 1 }
plane { y, 0 pigment { wood turbulence 0.1 scale 0.4 rotate x*90 } }
sphere { <-2.2, 0.8, 0>, 0.8 pigment { wood color_map { [0 rgb <0.9, 0.6, 0.3>] [0.7 rgb <0.5, 0.25, 0.1>] [1 rgb <0.3, 0.15, 0.05>] } turbulence <0.2, 0.3, 0.1> octaves 4 scale 0.15 rotate <30, 20, 0> } }
sphere { <0, 0.8, 0>, 0.8 pigment { marble turbulence 1.2 scale 0.6 } }
sphere { <2.2, 0.8, 0>, 0.8 pigment { marble color_map { [0 rgb 1] [0.5 rgb <0.2, 0.3, 0.4>] [1 rgb 0] } turbulence 0.8 omega 0.7 lambda 2.5 sine_wave scale 0.5 } }
sphere { <-2.2, 2.6, 1.5>, 0.6 pigment { agate scale 0.5 } }
sphere { <0, 2.6, 1.5>, 0.6 pigment { agate agate_turb 0.6 color_map { [0 rgb <0.1, 0.2, 0.5>] [1 rgb <0.9, 0.95, 1>] } scale 0.4 } }
sphere { <2.2, 2.6, 1.5>, 0.6 pigment { gradient y color_map { [0 rgb <1, 0.3, 0>] [1 rgb <0, 0.3, 1>] } turbulence 0.5 octaves 3 scale 0.5 } }
