// Ternary, logical operators on non-integer values, comparisons of floats.
// expect debug-matches-povray
#version 3.7;
#macro P(V) #debug concat("@@", str(V, 0, 9), "\n") #end
#declare A = 0.5;
P((A ? 1 : 2))
P(!A)
P((A & 2))
P((0.0 | -0.25))
P((A < 0.6 & A > 0.4))
P((A = 0.5 ? (A > 1 ? 3 : 4) : 5))
P((!(1 < 2)))
P((1 < 2 < 3))
