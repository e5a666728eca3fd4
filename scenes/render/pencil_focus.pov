// Pencils through a focus: a glass ball and a glass ellipsoid lens image a checker wall, so the
// refracted pencils cross (caustics) inside and behind them; the pencil tracer must fall back
// to exact tracing there instead of producing wrong pixels.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 1, -5> look_at <0, 1, 0> angle 45 }
light_source { <-3, 6, -6> color rgb 1 }
background { color rgb <0.3, 0.4, 0.5> }
plane { z, 4 pigment { checker color rgb 0.9, color rgb 0.1 scale 0.4 } }
plane { y, 0 pigment { color rgb 0.6 } }
sphere { <-0.9, 1, 0>, 0.8 pigment { color rgbf <1, 1, 1, 0.95> } finish { phong 0.5 } interior { ior 1.5 } }
sphere { 0, 1 scale <0.7, 0.9, 0.3> translate <0.95, 1, 0.2>
         pigment { color rgbf <1, 1, 1, 0.95> } interior { ior 1.6 } }
