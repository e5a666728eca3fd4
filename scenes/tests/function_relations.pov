// A function body is one expression of the full grammar: comparisons and & | need no
// parentheses there, unlike in a scene expression (POV-Ray's function syntax).
// expect debug-matches-povray
#version 3.7;
#declare F = function(a) { a < 1 }
#declare G = function(a, b) { a | b }
#declare H = function(a, b) { a >= b & b > 0 }
#declare K = function(x) { 2 * x + (x = 1) }
#debug concat("@@", str(F(0.5), 0, 3), " ", str(F(2), 0, 3), " ", str(G(0, 0), 0, 3), " ", str(G(0, 1), 0, 3), "\n")
#debug concat("@@", str(H(2, 1), 0, 3), " ", str(H(1, 2), 0, 3), " ", str(K(1), 0, 3), " ", str(K(2), 0, 3), "\n")
camera { location <0, 1, -3> look_at 0 }
