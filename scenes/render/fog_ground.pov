// fog: ground fog (fog_type 2) with fog_offset and fog_alt, its up vector turned by a rotate
// (a translate would be ignored), with a thin constant fog over it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1, 3> angle 65 }
light_source { <5, 10, -8> color rgb 1 }
background { rgb <0.3, 0.5, 0.9> }
fog { fog_type 2 distance 3 fog_offset 0.5 fog_alt 0.6 color rgb <0.9, 0.9, 1> rotate z*10 }
fog { distance 200 color rgbf <0.8, 0.6, 0.4, 0.5> }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.3 scale 2 } }
sphere { <0, 1.2, 4>, 1.2 pigment { rgb <0.3, 0.4, 0.9> } finish { specular 0.5 roughness 0.02 } }
box { <-4, 0, 8>, <-2, 3, 10> pigment { rgb <0.9, 0.7, 0.2> } }
cylinder { <3, 0, 6>, <3, 4, 6>, 0.5 pigment { rgb <0.8, 0.2, 0.2> } }
