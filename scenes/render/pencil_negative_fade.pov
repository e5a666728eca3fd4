// A light with a negative fade_distance: its attenuation 2 / (1 + (d / fade_distance)^p) is
// negative, so it darkens what it lights. The shading bound assumes a positive attenuation
// falling with the distance: pencil mode must trace those points exactly.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 0.5, 0> angle 45 }
light_source { <-3, 3, -3> color rgb 1 fade_distance -1 fade_power 1 }
light_source { <3, 4, -3> color rgb 0.6 }
background { color rgb 0.2 }
sphere { <0, 0.8, 0>, 1 pigment { color rgb <0.9, 0.7, 0.3> } finish { diffuse 0.8 } }
