// #while loops, nested, with the condition re-evaluated each time.
// expect debug-matches-povray
#version 3.7;
#declare I = 0;
#declare Sum = 0;
#while (I < 5)
  #declare J = 0;
  #while (J < I)
    #declare Sum = Sum + J;
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end
#debug concat("@@", str(I, 0, 0), " ", str(Sum, 0, 0), "\n")
#declare K = 10;
#while (K > 0) #declare K = K - 3; #end
#debug concat("@@", str(K, 0, 0), "\n")
#while (0) #debug "@@never\n" #end
#debug "@@done\n"
