// A default texture cannot be layered (POV-Ray: "Default texture cannot be layered.").
// expect error: error_default_texture_layered.pov:5:12: cannot be layered
#version 3.7;
#declare T = texture { pigment { rgb 1 } } texture { pigment { rgbt <0, 0, 0, 0.5> } }
#default { texture { T } }
sphere { 0, 1 }
