// A #for loop longer than the iteration limit stops.
// args: --max-iterations 100
// expect error: error_for_limit.pov:5:1: 100
#version 3.7;
#for (I, 1, 1000)
#end
