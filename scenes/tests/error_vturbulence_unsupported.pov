// vturbulence (like the function-only sum and prod) is a reserved word whose function pencil
// does not implement: reported as unsupported by name, not as a missing number.
// expect error: error_vturbulence_unsupported.pov:5:14: unsupported feature 'vturbulence' in an expression
#version 3.7;
#declare V = vturbulence(2, 0.5, 6, <0.3, 0.4, 0.5>);
