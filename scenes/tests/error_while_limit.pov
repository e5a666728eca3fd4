// An endless #while stops at the iteration limit.
// args: --max-iterations 100
// expect error: error_while_limit.pov:6:1: 100
#version 3.7;
#declare I = 0;
#while (I >= 0)
  #declare I = I + 1;
#end
