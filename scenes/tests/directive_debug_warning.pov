// #debug goes to stderr verbatim; #warning is a located warning.
// expect debug: first line
// expect debug: value 42 and more
// expect debug: no newline, then continued
// expect warning: directive_debug_warning.pov:10:1: warning: careful: 3
// expect stderr: #warning concat("careful: ", str(3, 0, 0))
#version 3.7;
#debug "first line\n"
#debug concat("value ", str(42, 0, 0), " and more\n")
#warning concat("careful: ", str(3, 0, 0))
#debug "no newline, "
#debug "then continued\n"
