// fog: reflected and refracted rays are fogged over each of their own segments, after their
// surface's colour (TraceRay's order); inside a glass ball that is not hollow no fog acts,
// inside a hollow one it does.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 2, -7> look_at <0, 1, 2> angle 60 }
light_source { <-5, 9, -6> color rgb 1 }
background { rgb <0.2, 0.3, 0.6> }
fog { distance 9 color rgbt <0.8, 0.8, 0.85, 0.1> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.15 } }
sphere { <-2.2, 1.2, 3>, 1.2 pigment { rgb 0.1 } finish { reflection 0.9 } }
sphere { <0.6, 1, 1>, 1 pigment { rgbf <1, 1, 1, 0.95> } interior { ior 1.0 } }
sphere { <2.8, 1, 2>, 1 pigment { rgbf <1, 1, 1, 0.95> } interior { ior 1.0 } hollow }
sphere { <0.5, 0.6, 7>, 0.6 pigment { rgb <0.9, 0.2, 0.1> } }
box { <-8, 0, 14>, <8, 6, 14.5> pigment { rgb <0.4, 0.8, 0.4> } finish { reflection 0.3 } }
