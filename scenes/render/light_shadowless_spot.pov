// POV-Ray keeps one light type, the last keyword's: a spotlight made `shadowless` afterwards
// is a fill light (no cone, no shadows, no highlights), and `shadowless` followed by
// `spotlight` leaves a spotlight that casts shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.6, 0> angle 45 }
light_source { <-3, 4, -3> color rgb 0.7 spotlight point_at <-0.8, 0.6, 0> radius 8 falloff 15 tightness 3 shadowless }
light_source { <3, 4, -3> color rgb 0.6 shadowless spotlight point_at <0.8, 0.6, 0> radius 10 falloff 18 tightness 2 }
background { color rgb 0.15 }
plane { y, 0 pigment { color rgb 0.6 } }
sphere { <-0.8, 0.6, 0>, 0.6 pigment { color rgb <0.9, 0.7, 0.3> } finish { phong 0.6 } }
sphere { <0.8, 0.6, 0>, 0.6 pigment { color rgb <0.3, 0.6, 0.9> } finish { phong 0.6 } }
