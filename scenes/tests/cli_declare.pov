// -D NAME=VALUE declares a float (POV-Ray's Declare=NAME=VALUE).
// args: -D Size=3 -D Half=0.5
// expect debug-matches-povray
// expect: objects[0].radius = 1.5
#version 3.7;
#ifndef (Size) #declare Size = 1; #end
#debug concat("@@", str(Size, 0, 3), " ", str(Half, 0, 3), "\n")
sphere { 0, Size * Half }
