// Arrays: 1-D and multi-dimensional, initialisers, dimension_size,
// dimensions, element assignment, arrays of vectors and strings.
// expect debug-matches-povray
#version 3.7;
#macro P(N, V) #debug concat("@@", N, "=", str(V, 0, 3), "\n") #end
#declare A = array[4];
#for (I, 0, 3) #declare A[I] = I * I; #end
P("A[3]", A[3])
P("size", dimension_size(A, 1))
P("dims", dimensions(A))
#declare B = array[2][3] { {1, 2, 3}, {4, 5, 6} };
P("B[1][2]", B[1][2])
P("B dims", dimensions(B))
P("B size 1", dimension_size(B, 1))
P("B size 2", dimension_size(B, 2))
#declare B[0][1] = 20;
P("B[0][1]", B[0][1] + B[1][0])
#declare S = array[3] { "a", "bc", "def" };
#debug concat("@@", S[2], S[0], "\n")
#declare V = array[2] { <1, 2, 3>, <4, 5, 6> };
#debug concat("@@", vstr(3, V[1] - V[0], ",", 0, 1), "\n")
P("V[1].y", V[1].y)
#declare C = array[2][2][2];
#declare C[1][0][1] = 7;
P("C", C[1][0][1])
#ifdef (C[0][0][0]) #debug "@@set\n" #else #debug "@@unset element\n" #end
#macro Total(Arr) #local T = 0; #for (I, 0, dimension_size(Arr, 1) - 1) #local T = T + Arr[I]; #end T #end
P("total", Total(A))
#declare I2 = 1;
P("index expr", A[I2 + 1])
#declare F = array[2] { 0.5, 1.5, };
P("trailing comma", F[1])
