// An animation: a ball orbits a glass cylinder; clock runs 0..1 over the frames.
// Render:  pencil render orbit.pov -o orbit.png +KFI1 +KFF24 +KI0 +KF1
// -w160 -h120
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 45 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.3 } }
cylinder { <0, 0.01, 0>, <0, 1.5, 0>, 0.6 pigment { color rgbf <1, 1, 1, 0.9> } interior { ior 1.4 } }
sphere { <2 * cos(2 * pi * clock), 0.4, 2 * sin(2 * pi * clock)>, 0.4
  pigment { color rgb <1, 0.3 + 0.5 * clock, 0.2> } finish { phong 0.6 reflection 0.1 } }
#debug concat("frame ", str(frame_number, 0, 0), " of ", str(final_frame, 0, 0), ", clock ", str(clock, 0, 4), "\n")
