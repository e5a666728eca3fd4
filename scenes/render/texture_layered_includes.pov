// layered textures from the standard include files: stones.inc (T_Stone, several layers of
// granite and marble) and woods.inc (T_Wood, a grain over a ring base).
#version 3.7;
#include "colors.inc"
#include "stones.inc"
#include "woods.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color White }
light_source { <4, 5, -5> color Gray50 }
plane { y, 0 texture { T_Stone24 scale 2 } }
sphere { <-1.8, 0.7, 0>, 0.7 texture { T_Stone5 } }
sphere { <0, 0.7, 0>, 0.7 texture { T_Stone23 } }
box { <1.0, 0, -0.6>, <2.6, 1.2, 0.6> texture { T_Wood10 scale 0.5 rotate y*70 } }
box { <-0.8, 0, -2.0>, <0.8, 0.4, -1.2> texture { T_Wood3 rotate y*90 } }
