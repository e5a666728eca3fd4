// Calling a macro with the wrong number of arguments.
// expect error: error_macro_arguments.pov:5:14: 2 parameters
#version 3.7;
#macro Two(A, B) (A + B) #end
#declare X = Two(1);
