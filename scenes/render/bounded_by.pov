// bounded_by as POV-Ray 3.7 applies it: only rays that meet the bounding object (or start inside
// it) test the object, so a bound smaller than its object cuts it along the bound's outline, not
// its surface. A quadric (unclipped), a quartic and CSG keep their bounds; a sphere's bound is removed (it is
// cheap to intersect) but its box stays, so the sphere is cut along that box's outline.
// The light casts no shadows: POV-Ray's shadow rays try the last blocking object first, outside
// the bounding hierarchy, so its shadows of bounded objects depend on the order pixels are traced.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 shadowless }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.4 } }
quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0 bounded_by { box { <-1, 0, -1>, <1, 1.2, 1> } }
          pigment { color rgb <0.9, 0.5, 0.2> } finish { phong 0.4 } translate <-1.8, 0, 0.5> }
union { sphere { <-0.4, 0.6, 0>, 0.6 } sphere { <0.4, 0.6, 0>, 0.6 } bounded_by { sphere { <0, 0.6, 0>, 0.7 } }
        pigment { color rgb <0.3, 0.8, 0.3> } }
sphere { <1.9, 0.6, 0.3>, 0.6 bounded_by { box { <1.5, 0, 0>, <2.3, 0.5, 1> } } pigment { color rgb <0.2, 0.5, 0.9> } }
intersection { sphere { 0, 1 } box { -0.7, 0.7 } bounded_by { clipped_by } clipped_by { plane { z, 0.2 } }
               pigment { color rgb <0.8, 0.3, 0.6> } translate <0.2, 0.7, -1.6> scale 0.6 }
// x^4 + y^4 = 0.15: an infinite rounded-square tube along z, bounded by a sphere: seen only
// through the sphere's outline
quartic { < 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
            1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -0.15 >
          bounded_by { sphere { 0, 1.1 } } pigment { color rgb <0.9, 0.8, 0.3> } rotate <20, 50, 0> translate <0.3, 2.1, 1.5> }
