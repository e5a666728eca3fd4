// emission: glowing objects (emission is not light; it adds to the surface colour).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 0.6 }
plane { y, 0 pigment { color rgb 0.5 } }
sphere { <-1.2, 0.6, 0>, 0.6 pigment { color rgb <1, 0.6, 0.2> } finish { emission 0.8 diffuse 0.2 } }
sphere { <0.2, 0.6, 0>, 0.6 pigment { color rgb <0.3, 0.9, 0.5> } finish { emission rgb <0.2, 0.5, 1> ambient 0 } }
sphere { <1.5, 0.5, -0.5>, 0.5 pigment { color rgbf <0.9, 0.9, 1, 0.5> } finish { emission 1 } }
