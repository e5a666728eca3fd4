// clipped_by: a sphere clipped by a plane (open, the inside shows) and a cylinder clipped by a box.
// allow pixel 15,33: the light grazes the clipped sphere's inside (n.L = 0.0005) and its shadow ray
//   meets the sphere again at t = 0.00091, inside the 1e-3 shadow tolerance, so the pixel is lit; POV-Ray
//   (+WT1) first tests the previous pixel's cached blocker without that tolerance and shadows it.
//   Rendering that pixel alone with povray +SC16 +EC16 +SR34 +ER34 (empty cache) gives pencil's value.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.7, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { <-1.2, 0.9, 0>, 0.9
  clipped_by { plane { <0.3, 1, -1>, 0.1 translate <-1.2, 0.9, 0> } }
  pigment { color rgb <0.9, 0.4, 0.3> }
}
cylinder { <1.2, 0.05, 0>, <1.2, 1.5, 0>, 0.6
  clipped_by { box { <0.5, -1, -0.3>, <2, 2, 1> } }
  pigment { color rgb <0.3, 0.6, 0.9> }
}
