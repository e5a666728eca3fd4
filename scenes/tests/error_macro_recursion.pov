// Runaway macro recursion is stopped with an error naming the macro.
// expect error: error_macro_recursion.pov:6:19: recursion
// expect stderr:   in macro 'Forever' called from error_macro_recursion.pov:6:19
// expect stderr:   in macro 'Forever' called from error_macro_recursion.pov:7:14
#version 3.7;
#macro Forever(N) Forever(N + 1) #end
#declare X = Forever(0);
