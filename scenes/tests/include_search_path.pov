// -I adds a library folder to the include search.
// args: -I include_lib
// expect debug-matches-povray
#version 3.7;
#include "library_only.inc"
#debug concat("@@", str(LibValue, 0, 1), "\n")
