// ripples and waves (the scene's wave sources: number_of_waves), with frequency and phase,
// and quilted with its control points, on a floor and spheres.
#version 3.7;
global_settings { assumed_gamma 1.0 number_of_waves 7 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-5, 9, -7> color rgb 1 }
plane { y, 0 pigment { color rgb 0.7 } normal { ripples 0.6 frequency 3 phase 0.25 scale 0.8 } finish { phong 0.5 } }
sphere { <-2.2, 0.8, 0>, 0.8 pigment { color rgb <0.9, 0.6, 0.2> } finish { phong 0.6 } normal { waves 0.5 frequency 2 scale 0.2 } }
sphere { <0, 0.8, 0>, 0.8 pigment { color rgb <0.3, 0.7, 0.9> } normal { quilted 0.8 control0 0.2 control1 0.9 scale 0.25 } }
sphere { <2.2, 0.8, 0>, 0.8 pigment { color rgb <0.8, 0.8, 0.3> } normal { ripples bump_size 1.2 scale 0.3 rotate <30, 0, 20> } }
