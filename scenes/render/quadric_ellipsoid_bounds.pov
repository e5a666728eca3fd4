// Quadric ellipsoids get a bounding box from their coefficients (x0 = -A^-1 b, extents
// sqrt(rho (A^-1)_kk)): with mixed terms (POV-Ray's own box stays unbounded), sheared, in CSG,
// clipped, inverted in a difference, and a negative definite one (its inside is unbounded: no
// box). The image must not change: every ellipsoid's hits lie in its box, pencil volumes
// near them can now be proven.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -6> look_at <0, 0.8, 0> angle 55 }
light_source { <5, 8, -4> color rgb 1 }
light_source { <-6, 3, -3> color rgb <0.4, 0.3, 0.6> }
background { color rgb <0.2, 0.3, 0.45> }
plane { y, 0 pigment { checker color rgb 0.8, color rgb 0.4 } finish { reflection 0.1 } }
// mixed terms, scaled and turned
quadric { <1, 1, 1>, <0.3, 0, 0.2>, <0, 0, 0>, -1 scale <0.5, 1.2, 0.4> rotate z*50 translate <-1.8, 1.1, 1>
  pigment { color rgb <0.8, 0.8, 0.2> } finish { phong 1 } }
// sheared, with linear terms (centre off the origin)
quadric { <2, 1, 1.5>, <0, 0.4, 0>, <-0.8, 0.3, 0.2>, -0.6 matrix <1, 0.4, 0, 0, 1, 0.3, 0.5, 0, 1, 0, 0, 0>
  translate <0.2, 1, 0.8> pigment { color rgb <0.3, 0.6, 0.9> } finish { specular 0.6 roughness 0.02 } }
// in CSG: cut by a plane, and a difference with an inverted ellipsoid
intersection {
  quadric { <1, 2, 1>, <0.5, 0, 0>, <0, 0, 0>, -0.5 }
  plane { y, 0.2 }
  pigment { color rgb <0.9, 0.4, 0.3> } translate <1.9, 0.7, -0.2>
}
difference {
  box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> }
  quadric { <4, 3, 4>, <1, 0, 0>, <0, 0, 0>, -1 translate <0, 1, -0.5> }
  pigment { color rgb <0.5, 0.9, 0.4> } rotate y*30 translate <-0.4, 0, -1.6>
}
// clipped by a sphere
quadric { <1, 1, 3>, <0, 0.6, 0>, <0, 0, 0>, -0.4 clipped_by { sphere { 0, 0.55 } }
  pigment { color rgb <0.9, 0.6, 0.9> } translate <1.2, 1.9, 1.5> }
// negative definite: the surface is an ellipsoid, its inside the space around it; in an
// intersection with a box that inside is what is drawn
intersection {
  quadric { <-1, -2, -1>, <0, 0, -0.3>, <0, 0, 0>, 0.3 }
  box { -0.7, 0.7 }
  pigment { color rgb <0.6, 0.6, 0.6> } translate <-2.6, 0.7, -0.8>
}
