// Textures from the standard include files: colors.inc, finish.inc, metals.inc, glass.inc.
#version 3.7;
#include "colors.inc"
#include "finish.inc"
#include "metals.inc"
#include "glass.inc"
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color White }
light_source { <4, 5, -5> color Gray50 }
background { color SkyBlue }
plane { y, 0 pigment { checker color White color DimGray } finish { Dull } }
sphere { <-1.8, 0.55, 0>, 0.55 texture { T_Gold_3C } }
sphere { <-0.6, 0.55, 0>, 0.55 texture { T_Chrome_4D } }
sphere { <0.6, 0.55, 0>, 0.55 texture { T_Glass3 } interior { I_Glass1 } }
sphere { <1.8, 0.55, 0>, 0.55 pigment { color Firebrick } finish { Shiny } }
box { <-0.4, 0, -1.6>, <0.4, 0.3, -1> texture { T_Copper_2B } }
