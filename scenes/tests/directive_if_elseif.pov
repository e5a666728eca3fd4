// #if / #elseif / #else chains, nesting, and skipped branches with
// undefined identifiers in them.
// expect debug-matches-povray
#version 3.7;
#macro Pick(N)
  #if (N < 0)
    #debug "@@negative\n"
  #elseif (N = 0)
    #debug "@@zero\n"
  #elseif (N < 10)
    #if (mod(N, 2) = 0) #debug "@@small even\n" #else #debug "@@small odd\n" #end
  #else
    #debug "@@large\n"
  #end
#end
Pick(-3) Pick(0) Pick(4) Pick(7) Pick(12)
#if (0)
  #declare X = Undefined_Thing + 1;
  sphere { bogus }
#else
  #debug "@@skipped branch ignored\n"
#end
#if (1) #debug "@@one\n" #elseif (Undefined_Too) #debug "@@bad\n" #end
