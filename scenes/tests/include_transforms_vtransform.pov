// transforms.inc: vtransform/vinv_transform (built on a transform function)
// and the *_Trans macros, applied to points.
// expect debug-matches-povray
#version 3.7;
#include "transforms.inc"
#macro V3(V) #debug concat("@@", vstr(3, V, ",", 0, 6), "\n") #end
V3(vtransform(<1, 0, 0>, transform { rotate z * 90 translate x }))
V3(vinv_transform(<1, 0, 0>, transform { rotate z * 90 translate x }))
V3(vtransform(<1, 2, 3>, Axis_Rotate_Trans(<1, 1, 1>, 40)))
V3(vtransform(<1, 2, 3>, Rotate_Around_Trans(<0, 0, 90>, <1, 1, 0>)))
V3(vtransform(<1, 2, 3>, Reorient_Trans(x, <1, 2, 2>)))
V3(vtransform(<1, 2, 3>, Shear_Trans(x, <1, 1, 0>, z)))
