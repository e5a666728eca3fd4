// #switch / #case / #range / #break / #else, including fall-through.
// expect debug-matches-povray
#version 3.7;
#macro T(V)
  #switch (V)
    #case (1)
      #debug "@@one\n"
    #break
    #case (2)
      #debug "@@two (falls through)\n"
    #case (3)
      #debug "@@three\n"
    #break
    #range (4, 6.5)
      #debug concat("@@range ", str(V, 0, 1), "\n")
    #break
    #case (7)
    #case (8)
      #debug "@@seven or eight\n"
    #break
    #else
      #debug concat("@@else ", str(V, 0, 1), "\n")
  #end
#end
T(1) T(2) T(3) T(4) T(6.5) T(6.6) T(7) T(8) T(0)
