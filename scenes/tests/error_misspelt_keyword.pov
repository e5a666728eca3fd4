// A misspelt keyword where an object modifier is expected: the error suggests the keyword.
// expect error: error_misspelt_keyword.pov:5:15: undeclared identifier 'pigmnet' (did you mean 'pigment'?)
// The exact text is in error_misspelt_keyword.stderr.
#version 3.7;
sphere { 0, 1 pigmnet { rgb 1 } }
