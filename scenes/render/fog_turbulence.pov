// fog: a ground fog and a constant fog with turbulence (turb_depth, octaves, omega, lambda):
// POV-Ray's noise at the middle of each ray's path through the fog thins or thickens it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.8, 2> angle 60 }
light_source { <-3, 9, -8> color rgb 1 }
background { rgb <0.05, 0.1, 0.3> }
fog { fog_type 2 distance 2 fog_offset 0 fog_alt 0.8 color rgb <0.8, 0.85, 1>
      turbulence <0.3, 0.3, 0.3> octaves 5 omega 0.4 lambda 2.2 turb_depth 0.6 }
fog { distance 30 color rgb <0.6, 0.4, 0.3> turbulence 0.5 }
plane { y, 0 pigment { checker color rgb 0.7 color rgb 0.25 } }
sphere { <-1.2, 1, 2>, 1 pigment { rgb <0.9, 0.8, 0.2> } }
sphere { <1.8, 0.7, 5>, 0.7 pigment { rgb <0.2, 0.6, 0.9> } }
