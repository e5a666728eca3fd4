// The standard include files load and their identifiers work.
// render: skip (the camera sits inside coincident surfaces: which one a ray meets first is rounding)
// expect debug-matches-povray
// expect: len(objects) = 4
// expect: objects[0].type = "box"
// expect: objects[0].corner1 = [-1, -1, -1]
// expect: objects[1].type = "cylinder"
// expect: objects[1].material.pigment.color = [0, 0, 1, 0, 0]
#version 3.7;
#include "colors.inc"
#include "finish.inc"
#include "metals.inc"
#include "golds.inc"
#include "glass.inc"
#include "shapes.inc"
#include "consts.inc"
#include "math.inc"
#include "transforms.inc"
#include "strings.inc"
#macro V3(V) #debug concat("@@", vstr(3, V, ",", 0, 6), "\n") #end
#debug concat("@@", vstr(5, Red, ",", 0, 6), "\n")
#debug concat("@@", vstr(5, MediumAquamarine, ",", 0, 6), "\n")
#debug concat("@@", vstr(5, Clear, ",", 0, 6), "\n")
#debug concat("@@", str(Crown_Glass_Ior, 0, 6), " ", str(Diamond_Ior, 0, 6), "\n")
#debug concat("@@", str(even(4), 0, 0), " ", str(odd(4), 0, 0), "\n")
#debug concat("@@", str(sind(30), 0, 6), " ", str(acosd(0.5), 0, 6), "\n")
#debug concat("@@", str(VDist(<1, 2, 3>, <4, 6, 3>), 0, 6), "\n")
#debug concat("@@", str(VAngleD(x, <1, 1, 0>), 0, 6), "\n")
#debug concat("@@", str(clip(5, 0, 1), 0, 3), " ", str(Interpolate(0.5, 0, 1, 10, 20, 1), 0, 3), "\n")
object { Cube texture { T_Gold_3C } }
object { Disk_Y pigment { Blue } finish { Shiny } }
sphere { 0, 1 texture { T_Glass3 } interior { I_Glass } }
sphere { 0, 1 texture { T_Chrome_4D } }
