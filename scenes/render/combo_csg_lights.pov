// Combination: CSG (difference, merge, clipped_by) of checkered and transparent parts under coloured spotlights.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <1, 3, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 6, -3> color rgb <1, 0.7, 0.5> spotlight point_at <-0.5, 0, 0> radius 25 falloff 40 tightness 2 }
light_source { <4, 6, -4> color rgb <0.5, 0.7, 1> }
light_source { <0, 3, -4> color rgb 0.2 shadowless }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
difference {
  cylinder { <0, 0, 0>, <0, 1.2, 0>, 0.9 }
  cylinder { <0, 0.3, 0>, <0, 1.3, 0>, 0.7 }
  box { <-1, 0.6, -1>, <0, 1.3, 0> }
  pigment { checker color rgb <0.9, 0.8, 0.4> color rgb <0.4, 0.2, 0.1> scale 0.3 }
  finish { phong 0.5 }
  translate x*-1
}
merge {
  sphere { <0, 0.6, 0>, 0.5 }
  cylinder { <0, 0.6, 0>, <0, 1.5, 0>, 0.25 }
  pigment { color rgbf <0.6, 1, 0.7, 0.8> }
  interior { ior 1.3 }
  translate <1.4, 0, -0.3>
}
cone { <0, 0, 0>, 0.5, <0, 1, 0>, 0.1
  clipped_by { plane { z, 0 } }
  pigment { color rgb <0.8, 0.3, 0.6> }
  translate <0.3, 0, -1.4>
}
