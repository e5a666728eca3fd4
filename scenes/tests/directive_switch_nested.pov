// #switch inside #if, #while and #for bodies: the first #case after the switch's value belongs
// to the switch (it was once run as a stray clause while the value's parser looked ahead, so a
// switch anywhere but at the top level failed with "#case outside of a #switch").
// expect debug-matches-povray
#version 3.7;
#if (1)
  #switch (0)
    #case (0)
      #debug "@@if: zero\n"
    #break
    #case (1)
      #debug "@@if: one\n"
    #break
  #end
#end
#declare I = 0;
#while (I < 3)
  #switch (I - 1)
    #case (-1)
      #debug "@@while: minus one\n"
    #case (0)
      #debug concat("@@while: zero or fell through at ", str(I, 0, 0), "\n")
    #break
    #range (1, 5)
      #debug "@@while: range\n"
    #break
  #end
  #declare I = I + 1;
#end
#for (J, 0, 2)
  #switch (J)
    #case (5)
      #debug "@@for: never\n"
    #break
    #else
      #debug concat("@@for: else ", str(J, 0, 0), "\n")
  #end
#end
