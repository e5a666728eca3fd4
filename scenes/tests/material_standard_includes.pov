// Textures and finishes from the standard include files.
// expect: objects[0].material.finish.specular = 1
// expect: objects[0].material.finish.roughness = 0.001
// expect: objects[1].material.finish.brilliance = 4
// expect: objects[1].material.finish.specular = 0.6
// expect: objects[1].material.finish.roughness = 0.0125
// expect: objects[2].material.pigment.color = [1, 0, 0, 0, 0]
// expect: objects[2].material.finish.ambient = [1, 1, 1]
// expect: objects[2].material.finish.diffuse = 0
// expect: objects[3].material.interior = {"ior": 1.5, "fade_distance": 1, "fade_power": 2, "fade_color": [0, 0, 0]}
#version 3.7;
#include "colors.inc"
#include "finish.inc"
#include "golds.inc"
#include "glass.inc"
sphere { 0, 1 pigment { White } finish { Shiny } }
sphere { 0, 1 texture { T_Gold_3C } }
sphere { 0, 1 pigment { Red } finish { Luminous } }
sphere { 0, 1 texture { T_Glass3 } interior { I_Glass1 } }
