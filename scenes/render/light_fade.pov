// fade_distance / fade_power: a linear-fading and a quadratic-fading light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.3, 0> angle 55 }
light_source { <-2, 1.5, 0> color rgb <1, 0.8, 0.6> * 1.5 fade_distance 1 fade_power 1 }
light_source { <2, 1.5, 0> color rgb <0.6, 0.8, 1> * 2 fade_distance 1.5 fade_power 2 }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { <0, 0.5, 0>, 0.5 pigment { color rgb 0.9 } }
