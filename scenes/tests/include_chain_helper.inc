// helper for include_chain.pov (included twice)
#ifndef (Count) #declare Count = 0; #end
#declare Count = Count + 1;
#declare Level1 = 10;
#debug "@@level 1\n"
#include "include_chain_helper2.inc"
#debug "@@level 1 again\n"
