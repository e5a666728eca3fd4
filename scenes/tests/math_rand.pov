// seed and rand must produce POV-Ray's exact sequence.
// expect debug-matches-povray
#version 3.7;
#macro P(V) #debug concat("@@", str(V, 0, 9), "\n") #end
#declare S = seed(42);
P(rand(S)) P(rand(S)) P(rand(S))
#declare T = seed(0);
P(rand(T)) P(rand(T))
#declare U = seed(123456);
#declare Sum = 0;
#for (I, 1, 100) #declare Sum = Sum + rand(U); #end
P(Sum)
#declare S2 = seed(42);
P(rand(S2))
