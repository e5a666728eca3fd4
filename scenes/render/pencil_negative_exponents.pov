// Lighting terms with negative exponents, which POV-Ray accepts and which turn the terms
// around: a spot factor cos^t with t < 0, brightest at the cone's edge (on the floor, where
// flat patches take their light from a model, and on the balls), negative brilliance and
// phong_size (terms growing toward the terminator and away from the mirror direction). The
// shading bounds assume the terms monotone the usual way: pencil mode must trace those points
// exactly.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> angle 50 }
light_source { <-1, 4, -1> color rgb 0.5 spotlight point_at <0, 0, 0> radius 40 falloff 60 tightness -5 }
light_source { <-4, 5, -4> color rgb 0.4 }
background { color rgb 0.2 }
plane { y, 0 pigment { color rgb 0.6 } finish { diffuse 0.8 } }
sphere { <-1.3, 0.7, 0>, 0.7 pigment { color rgb <0.9, 0.7, 0.3> } finish { diffuse 0.8 brilliance -2 } }
sphere { <1.3, 0.7, 0>, 0.7 pigment { color rgb <0.3, 0.6, 0.9> } finish { diffuse 0.3 phong 0.5 phong_size -2 } }
sphere { <0, 0.5, 1.5>, 0.5 pigment { color rgb <0.8, 0.8, 0.8> } finish { diffuse 0.7 } }
