// text in CSG: the letters' inside test (the outline's crossing parity and the extrusion's
// depth) cuts a box through (the letters reach beyond both faces), and a second font with kerning (cyrvetic.ttf) stands behind, glassy.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 0.9, -3> look_at <0, 0.45, 0> angle 55 }
light_source { <-2, 5, -4> color rgb 1 }
background { color rgb <0.5, 0.6, 0.75> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 scale 0.4 } }
difference {
  box { <-1.3, 0, 0>, <1.3, 0.8, 0.25> }
  text { ttf "timrom.ttf" "OBAD" 0.5, 0 scale 0.7 translate <-1.05, 0.15, -0.05> }
  pigment { color rgb <0.3, 0.5, 0.8> }
}
text {
  ttf "cyrvetic.ttf" "AVATAR" 0.2, <0.02, 0, 0>
  pigment { color rgbf <0.9, 1, 0.9, 0.6> }
  interior { ior 1.3 }
  scale 0.5 translate <-1, 0.9, 1>
}
