// Spheres of negative radius, which POV-Ray 3.7 accepts: on their own they are never seen
// (their bounding box comes out inside out and culls every ray, shadow rays too); in an
// intersection, or scaled into an ellipsoid, they are drawn with the radius's size. Pencil
// mode's volumes take the size too.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.7, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { <0, 1, 0>, -0.7 pigment { color rgb <0.3, 0.9, 0.3> } }
intersection { sphere { <0, 0, -0.5>, -1 } sphere { <0, 0, 0.5>, 1 } translate <-1.6, 1, 0>
               pigment { color rgb <0.9, 0.3, 0.3> } }
sphere { <1.6, 0.8, 0>, -0.5 scale <1, 1.4, 1> pigment { color rgb <0.3, 0.4, 0.9> } }
