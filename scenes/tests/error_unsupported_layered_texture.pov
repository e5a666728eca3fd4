// Layered textures (two texture blocks in one declaration, as in
// textures.inc) are an unsupported feature and must be named as such.
// expect error: error_unsupported_layered_texture.pov:5:44: layered
#version 3.7;
#declare T = texture { pigment { rgb 1 } } texture { pigment { rgbt <0, 0, 0, 0.5> } }
sphere { 0, 1 texture { T } }
