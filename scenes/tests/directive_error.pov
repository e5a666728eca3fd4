// #error stops the parse with the user's message at the directive.
// expect error: directive_error.pov:7:3: stop here: 5
// expect stderr:   #error concat("stop here: ", str(N, 0, 0))
#version 3.7;
#declare N = 5;
#if (N > 3)
  #error concat("stop here: ", str(N, 0, 0))
#end
sphere { 0, 1 }
