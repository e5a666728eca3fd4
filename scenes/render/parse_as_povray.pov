// Settings POV-Ray takes as it takes them rather than refusing: a colour right after a
// pigment identifier makes that plain colour (even after a checker), roughness 0 is the
// specular exponent 0 (with a warning), and a max_trace_level under 1 is 1.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 0.5 }
camera { location <0, 1, -4> look_at <0, 0.5, 0> }
light_source { <-5, 5, -5> color rgb 1 }
background { color rgb 0.3 }
#declare Green = pigment { color rgb <0, 1, 0> }
#declare Board = pigment { checker color rgb 1 color rgb 0 }
plane { y, 0 pigment { Board color rgb <0.8, 0.3, 0.3> } finish { reflection 0.5 } }
sphere { <-0.8, 0.7, 0>, 0.6 pigment { Green transmit 0.5 } }
sphere { <0.8, 0.7, 0>, 0.6 pigment { Green rgb <0.2, 0.4, 0.9> } finish { specular 0.4 roughness 0 } }
