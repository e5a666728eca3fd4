// diffuse and brilliance: low and high diffuse, brilliance 0.5, 3 and 10.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { <-2, 0.5, 0>, 0.45 pigment { color rgb 0.9 } finish { diffuse 0.2 } }
sphere { <-1, 0.5, 0>, 0.45 pigment { color rgb 0.9 } finish { diffuse 1 } }
sphere { <0, 0.5, 0>, 0.45 pigment { color rgb 0.9 } finish { brilliance 0.5 } }
sphere { <1, 0.5, 0>, 0.45 pigment { color rgb 0.9 } finish { brilliance 3 } }
sphere { <2, 0.5, 0>, 0.45 pigment { color rgb 0.9 } finish { brilliance 10 diffuse 0.9 } }
