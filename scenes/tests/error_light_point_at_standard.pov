// A point_at (or radius, falloff, tightness) needs a light type with an axis: after
// `shadowless`, the last type keyword, the light is a fill light and POV-Ray stops there.
// expect error: error_light_point_at_standard.pov:6:59: 'point_at' cannot be used with a standard light source (only after spotlight or parallel)
#version 3.7;
global_settings { assumed_gamma 1 }
light_source { <0, 5, 0> color rgb 1 spotlight shadowless point_at <0, 0, 0> }
sphere { 0, 1 }
