// reflection { fresnel }: ior from the interior decides the reflection; with and without a minimum.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } finish { reflection { 0, 1 fresnel } } interior { ior 1.33 } }
sphere { <-1, 0.8, 0>, 0.8 pigment { color rgb 0.1 } finish { reflection { 1 fresnel } } interior { ior 2.4 } }
sphere { <1.1, 0.6, -0.5>, 0.6 pigment { color rgb <0.6, 0.2, 0.2> } finish { reflection { 0.1, 1 fresnel on } } interior { ior 1.5 } }
