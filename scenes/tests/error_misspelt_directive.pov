// A misspelt directive is reported by the scanner with the directive it most likely means.
// expect error: error_misspelt_directive.pov:5:1: unknown directive '#delcare' (did you mean '#declare'?)
// The exact text is in error_misspelt_directive.stderr.
#version 3.7;
#delcare Size = 1;
