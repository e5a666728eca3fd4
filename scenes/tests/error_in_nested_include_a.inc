// helper for error_in_nested_include.pov
#declare Q = Undefined_In_Include + 1;
