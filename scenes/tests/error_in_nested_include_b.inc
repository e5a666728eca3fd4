// helper for error_in_nested_include.pov
#include "error_in_nested_include_a.inc"
