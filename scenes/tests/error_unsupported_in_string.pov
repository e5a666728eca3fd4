// An unsupported function where a string is expected is reported as unsupported, not as a
// missing string.
// expect error: error_unsupported_in_string.pov:5:26: unsupported feature 'datetime' in a string
#version 3.7;
#declare S = concat("a", datetime(now));
