// Dot members of vectors and colours.
// expect debug-matches-povray
#version 3.7;
#macro P(V) #debug concat("@@", str(V, 0, 9), "\n") #end
#declare V = <1, 2, 3>;
#declare C = rgbft <0.1, 0.2, 0.3, 0.4, 0.5>;
#declare W = <4, 5>;
P(V.x) P(V.y) P(V.z)
P(V.u) P(V.v)
P(W.u) P(W.v)
P(C.red) P(C.green) P(C.blue) P(C.filter) P(C.transmit)
P(C.x) P(C.t)
P(<7, 8, 9>.y)
P((V + 1).z)
P(V.x + V.y * V.z)
