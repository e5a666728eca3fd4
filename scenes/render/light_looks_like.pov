// light_source { looks_like { object } }: the object is moved to the light's location, then
// follows the light's transforms, and casts no shadows (a bulb around the light lets its light
// out); from an identifier too.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.8, 0> angle 50 }
#declare Bulb = sphere { 0, 0.25 pigment { color rgb <1, 0.9, 0.5> } finish { ambient 1 diffuse 0 } }
light_source { <0, 0, 0> color rgb 1 looks_like { Bulb } translate <-1.5, 2, 0> }
light_source { <1, 1.5, -1> color rgb 0.5 looks_like { sphere { 0, 0.15 pigment { color rgb <0.5, 0.8, 1> } finish { ambient 1 } } } }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.4 } }
sphere { <0, 0.6, 0.5>, 0.6 pigment { color rgb <0.8, 0.3, 0.2> } finish { phong 0.5 } }
box { <1.2, 0, 0.5>, <2, 0.8, 1.3> pigment { color rgb <0.2, 0.6, 0.3> } }
