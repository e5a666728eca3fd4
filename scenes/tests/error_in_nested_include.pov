// An error two includes deep names the resolved include file and lists
// the include chain, innermost first.
// expect error: error_in_nested_include_a.inc:2:14: undeclared identifier 'Undefined_In_Include'
// expect stderr:   included from error_in_nested_include.pov:7:1
// expect stderr:   included from error_in_nested_include_b.inc:2:1
#version 3.7;
#include "error_in_nested_include_b.inc"
