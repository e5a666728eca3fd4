// ambient: 0, the default 0.1, a bright value, a coloured ambient, and ambient_light.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <1, 0.9, 0.8> }
camera { location <0, 1.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 0.7 }
plane { y, 0 pigment { color rgb 0.8 } finish { ambient 0 } }
sphere { <-2, 0.5, 0>, 0.5 pigment { color rgb <0.9, 0.5, 0.3> } finish { ambient 0 } }
sphere { <-0.7, 0.5, 0>, 0.5 pigment { color rgb <0.9, 0.5, 0.3> } }
sphere { <0.6, 0.5, 0>, 0.5 pigment { color rgb <0.9, 0.5, 0.3> } finish { ambient 0.6 } }
sphere { <1.9, 0.5, 0>, 0.5 pigment { color rgb <0.9, 0.5, 0.3> } finish { ambient rgb <0.1, 0.4, 0.6> } }
