// normal_map (normals blended by a pattern's value), a declared normal modified in place, a
// layered texture whose layers have normals of their own, the default texture's normal, and
// perturbed normals on a mirror and on glass (reflection kept off the surface by the raw normal,
// refraction about the top layer's normal).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 60 }
light_source { <-5, 9, -7> color rgb 1 }
#declare N = normal { bumps 0.5 scale 0.2 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 } normal { gradient x normal_map { [0.3 N] [0.7 ripples 1 scale 0.5] } scale 2 } }
sphere { <-2.3, 0.9, 0>, 0.9 pigment { color rgb 0.2 } finish { reflection 0.8 phong 1 } normal { N 1.5 } }
sphere { <0, 0.9, 0>, 0.9 pigment { color rgbf <0.95, 0.95, 1, 0.9> } finish { phong 0.8 reflection 0.1 }
  normal { waves 0.4 scale 0.3 } interior { ior 1.5 } }
sphere { <2.3, 0.9, 0>, 0.9
  texture { pigment { color rgb <0.8, 0.3, 0.2> } normal { dents 2 scale 0.2 } }
  texture { pigment { gradient y color_map { [0 rgbt <0, 0, 1, 1>] [0.5 rgbt <1, 1, 1, 0.2>] [1 rgbt <0, 0, 1, 1>] } scale 0.3 } finish { phong 0.9 } normal { wrinkles 0.5 scale 0.3 } } }
#default { normal { bumps 0.3 scale 0.1 } }
sphere { <0, 2.6, 2>, 0.6 pigment { color rgb <0.9, 0.9, 0.5> } }
