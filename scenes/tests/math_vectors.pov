// Vector functions vlength vnormalize vdot vcross vrotate vaxis_rotate.
// expect debug-matches-povray
#version 3.7;
#macro P(V) #debug concat("@@", str(V, 0, 9), "\n") #end
#macro V3(V) #debug concat("@@", vstr(3, V, ",", 0, 9), "\n") #end
P(vlength(<3, 4, 12>)) P(vlength(x))
V3(vnormalize(<1, 2, 2>)) V3(vnormalize(<0, -5, 0>))
P(vdot(<1, 2, 3>, <4, -5, 6>))
V3(vcross(x, y)) V3(vcross(<1, 2, 3>, <4, 5, 6>))
V3(vrotate(<1, 0, 0>, <0, 0, 90>))
V3(vrotate(<1, 2, 3>, <30, 45, 60>))
V3(vrotate(<0, 1, 0>, <90, 0, 0>))
V3(vaxis_rotate(<1, 0, 0>, <0, 0, 1>, 90))
V3(vaxis_rotate(<1, 2, 3>, <1, 1, 0>, 33))
V3(vaxis_rotate(<0, 0, 1>, y, -90))
P(vlength(vcross(<1, 2, 3>, <1, 2, 3>)))
