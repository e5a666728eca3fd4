// text: a TrueType string extruded, seen at an angle so that the front face, the walls of its
// lines and splines and the counters of the letters all show; lit so that the walls shade.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.6, 1.4, -3.2> look_at <1.6, 0.35, 0> angle 50 }
light_source { <-3, 6, -5> color rgb 1 }
light_source { <6, 2, -2> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.45> }
plane { y, -0.01 pigment { checker color rgb 0.8 color rgb 0.4 scale 0.5 } }
text {
  ttf "timrom.ttf" "Pencil & gQ", 0.3, 0
  pigment { color rgb <0.9, 0.6, 0.2> }
  finish { phong 0.6 }
  rotate <0, -10, 0>
  translate <0, 0.05, 0>
}
