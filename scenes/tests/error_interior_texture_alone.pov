// An interior_texture needs the object to have a texture of its own (POV-Ray: "Interior texture
// requires an exterior texture."), given before or after it.
// expect error: error_interior_texture_alone.pov:5:15: needs the object to have a texture
#version 3.7;
sphere { 0, 1 interior_texture { pigment { color rgb 1 } } }
sphere { 0, 2 interior_texture { pigment { color rgb 1 } } texture { pigment { color rgb 0 } } }
