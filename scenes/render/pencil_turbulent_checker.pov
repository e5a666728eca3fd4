// Checkers warped by turbulence: their edges are not the cells' planes, so no pencil may
// take one cell's colour for its footprint (a ball, where sub-pencils share shading, and a
// floor, where flat patches take their light from a model).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.6, -4> look_at <0, -0.2, 0> angle 45 }
light_source { <-5, 5, -5> color rgb 1 }
background { color rgb 0.2 }
sphere { 0, 1 pigment { checker color rgb 1 color rgb 0 turbulence 0.6 scale 0.4 } finish { diffuse 0.8 } }
plane { y, -1 pigment { checker color rgb 1 color rgb 0.1 turbulence 0.8 scale 0.5 } finish { diffuse 0.7 } }
