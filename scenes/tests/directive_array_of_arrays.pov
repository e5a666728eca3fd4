// An array element that is an array is indexed in turn (A[1][0]), and a function's name alone
// declares a copy of the function ("#declare G = F;"), as POV-Ray 3.7 reads them (pencil
// reported "too many indices" and "expected '('").
// expect debug-matches-povray
#version 3.7;
#declare A = array[2] { array[1] { 7 }, array[3] { 8, 9, 10 } };
#debug concat("@@", str(A[1][0], 0, 0), " ", str(A[1][2] + A[0][0], 0, 0), " ", str(dimension_size(A[1], 1), 0, 0), "\n")
#declare B = array[2][2] { { array[1] { 1 }, array[1] { 2 } }, { array[1] { 3 }, array[2] { 4, 5 } } };
#debug concat("@@", str(B[1][1][1], 0, 0), "\n")
#declare F = function(x) { x * 2 }
#declare G = F;
#debug concat("@@", str(G(2), 0, 3), " ", str(F(3) + 1, 0, 3), "\n")
// an element assigned an array, read through a macro's parameter (passed by reference)
#macro Show(X) #debug concat("@@", str(X, 0, 0), "\n") #end
#declare C = array[2];
#declare C[0] = array[2] { 1, 2 };
Show(C[0][1])
Show(A[1][2] * 2)
// an inner element written in place, through a copy (which shares nothing) and by a macro's
// parameter passed by reference
#declare C[0][1] = 5;
#declare D = C;
#declare D[0][0] = 6;
#macro SetTo9(X) #declare X = 9; #end
SetTo9(C[0][0])
#debug concat("@@", str(C[0][0], 0, 0), str(C[0][1], 0, 0), str(D[0][0], 0, 0), str(D[0][1], 0, 0), "\n")
