// An array element passed alone to a macro is passed by reference, as in POV-Ray; with more
// than the element (A[2] + 1) it is a value.
// expect debug-matches-povray
#version 3.7;
#macro Inc(P) #declare P = P + 1; #end
#macro Twice(Q) #declare R = Q * 2; #end
#declare A = array[3] {1, 2, 3};
Inc(A[1])
Inc(A[1])
Twice(A[2] + 1)
#debug concat("@@", str(A[0], 0, 0), " ", str(A[1], 0, 0), " ", str(A[2], 0, 0), " ", str(R, 0, 0), "\n")
