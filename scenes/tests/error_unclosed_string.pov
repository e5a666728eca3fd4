// A string without its closing quote is reported where it starts.
// expect error: error_unclosed_string.pov:4:8: string
#version 3.7;
#debug "no end
sphere { 0, 1 }
