// CSG on a disc: a disc's inside is the half-space behind it, but its bounding box is thin,
// and POV-Ray's bounding hierarchy tests the intersection only for rays that meet the
// intersection of its children's boxes. The box faces behind the disc, which the CSG alone
// would keep, are seen only where that box lets rays through; in both modes, as in POV-Ray.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -4> look_at <0, 0, 0> angle 55 }
light_source { <-2, 4, -1> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
intersection { disc { <0, -0.5, 0>, y, 4 } box { <-3, -1, -1>, <3, 1, 3> } pigment { color rgb 0.5 } }
intersection { disc { <0, 0, 0>, z, 0.8, 0.3 } box { <-1, -1, -1>, <1, 1, 1> } translate <1.6, 0.9, 0.5>
               pigment { checker color rgb 0.9 color rgb 0.2 scale 0.2 } finish { reflection 0.2 } }
