// #for with default, negative and fractional steps; the loop variable after.
// expect debug-matches-povray
#version 3.7;
#macro L(T) #debug concat("@@", T, "\n") #end
#declare S = "";
#for (I, 1, 5) #declare S = concat(S, str(I, 0, 0), " "); #end
L(S)
#declare S = "";
#for (I, 5, 1, -1) #declare S = concat(S, str(I, 0, 0), " "); #end
L(S)
#declare S = "";
#for (I, 0, 1, 0.25) #declare S = concat(S, str(I, 0, 2), " "); #end
L(S)
#declare S = "";
#for (I, 1, 0, -0.3) #declare S = concat(S, str(I, 0, 2), " "); #end
L(S)
#declare S = "";
#for (I, 3, 1) #declare S = concat(S, "x"); #end
L(concat("[", S, "]"))
#declare N = 0;
#for (I, 0, 10, 3) #declare N = N + 1; #end
L(concat(str(N, 0, 0), " ", str(I, 0, 2)))
