// A misspelt built-in function inside an expression: keywords are suggested there too.
// expect error: error_misspelt_function.pov:6:19: undeclared identifier 'sine' (did you mean 'sin'?)
// The exact text is in error_misspelt_function.stderr.
#version 3.7;
#declare Angle = 30;
#declare Height = sine(radians(Angle));
