// turbulence whose lambda and omega are not floats exactly (woods.inc's T_Wood35: lambda 2.425,
// omega 0.65725): POV-Ray keeps both as floats and scales its octaves by those, which moves the
// higher octaves' noise; a wood grain, a marble and a turbulence warp, far enough from the
// origin that six octaves of 2.425 reach noise cells a thousand units out.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -3> look_at 0 angle 50 }
light_source { <-3, 5, -6> color rgb 1 }
plane { z, 0.5 pigment { wood turbulence 0.03725 omega 0.65725 lambda 2.425
  color_map { [0 rgb 0] [1 rgb 1] } scale 0.05 translate <13, 7, 0> } finish { diffuse 0 ambient 1 } }
sphere { <-0.7, 0, 0>, 0.5 pigment { marble turbulence 0.9 omega 0.61 lambda 2.3
  color_map { [0 rgb <0.9, 0.8, 0.6>] [1 rgb <0.2, 0.1, 0.05>] } scale 0.05 translate <20, -9, 4> } }
sphere { <0.7, 0, 0>, 0.5 pigment { gradient x color_map { [0 rgb <1, 0.3, 0>] [1 rgb <0, 0.3, 1>] }
  turbulence 0.6 octaves 7 omega 0.7 lambda 2.1 scale 0.04 translate <-30, 11, 2> } }
