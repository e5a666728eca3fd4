// Nested includes: declarations made in included files are visible after
// the #include, and include files can include others.
// expect debug-matches-povray
#version 3.7;
#debug "@@main before\n"
#include "include_chain_helper.inc"
#debug concat("@@main after: ", str(Level1 + Level2, 0, 0), "\n")
#include "include_chain_helper.inc"
#debug concat("@@count ", str(Count, 0, 0), "\n")
