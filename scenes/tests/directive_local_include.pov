// #local inside an include file stays there; #declare goes global.
// expect debug-matches-povray
#version 3.7;
#declare Shared = 1;
#include "directive_local_include_helper.inc"
#debug concat("@@", str(Shared, 0, 0), "\n")
#ifdef (Private) #debug "@@Private leaked\n" #else #debug "@@Private undefined\n" #end
#debug concat("@@", str(FromInclude, 0, 0), "\n")
