// #error inside a macro defined in an include file: the location is in the
// include, and the macro call is reported (the include itself is finished).
// expect error: directive_error_in_macro_helper.inc:3:3: bad size -1
// expect stderr:   in macro 'Check' called from directive_error_in_macro.pov:8:1
#version 3.7;
// the include defines Check(), which #errors on a negative size
#include "directive_error_in_macro_helper.inc"
Check(-1)
