// no_shadow inside CSG, as POV-Ray's parser and bounding hierarchy see it: a split union's
// children cast shadows by their own flags; a clipped union is not split, so its children's
// flags are ignored; so do a merge and an intersection (POV-Ray 3.7.0 renders a merge's
// no_shadow child with its shadow); a parent's no_shadow reaches every child.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -9> look_at <0, 0, 0.5> angle 50 }
light_source { <-3, 12, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.85 } }
#declare Post = cylinder { <0, 0, 0>, <0, 1.6, 0>, 0.35 }
union { // split: the left post casts no shadow, the right one does
  object { Post translate <-4.2, 0.01, 1.5> no_shadow }
  object { Post translate <-3.2, 0.01, 1.5> }
  pigment { color rgb <0.9, 0.4, 0.3> }
}
union { // clipped, so not split: both cast shadows
  object { Post translate <-1.6, 0.01, 1.5> no_shadow }
  object { Post translate <-0.6, 0.01, 1.5> }
  clipped_by { box { <-3, 0, 0>, <1, 1.4, 3> } }
  pigment { color rgb <0.3, 0.8, 0.4> }
}
merge { // children's flags ignored: the sphere casts its shadow
  sphere { <1.6, 1.0, 1.5>, 0.7 no_shadow }
  object { Post translate <1.6, 0.01, 1.5> }
  pigment { color rgb <0.3, 0.5, 0.9> }
}
intersection { // children's flags ignored: it casts a shadow
  sphere { <3.8, 0.8, 1.5>, 0.8 no_shadow }
  box { <3.0, 0.01, 0.9>, <4.6, 1.4, 2.1> }
  pigment { color rgb <0.9, 0.8, 0.3> }
}
union { // the parent's flag reaches both children: no shadow
  sphere { <-2, 0.5, -1.5>, 0.5 }
  sphere { <0, 0.5, -1.5>, 0.5 }
  no_shadow
  pigment { color rgb <0.7, 0.7, 0.7> }
}
union { // every child has the flag, so the union has it (and stays unsplit here: clipped)
  sphere { <2, 0.5, -1.5>, 0.5 no_shadow }
  sphere { <3.4, 0.5, -1.5>, 0.5 no_shadow }
  clipped_by { plane { y, 0.9 } }
  pigment { color rgb <0.8, 0.5, 0.9> }
}
