// Float to vector promotion, vector arithmetic, 2-D/4-D vectors.
// expect debug-matches-povray
#version 3.7;
#macro V3(V) #debug concat("@@", vstr(3, V, ",", 0, 9), "\n") #end
V3(<1, 2, 3> + 1)
V3(2 * <1, 2, 3>)
V3(<1, 2, 3> * <4, 5, 6>)
V3(<1, 2, 3> / 2)
V3(6 / <1, 2, 3>)
V3(-<1, -2, 3>)
#declare F = <0, 0, 0> + 5;
V3(F)
V3(<1, 2, 3> - <3, 2, 1> * 2)
V3(x + 2 * y - z)
V3(<1, 2> + 0)
#declare A = <1, 2, 3>;
#declare A = A * 3;
V3(A)
#debug concat("@@", vstr(2, <1.5, 2.5>, " ", 0, 3), "\n")
#debug concat("@@", vstr(4, <1, 2, 3, 4>, ",", 0, 3), "\n")
#debug concat("@@", vstr(5, <1, 2, 3, 4, 5> * 2, ",", 0, 3), "\n")
