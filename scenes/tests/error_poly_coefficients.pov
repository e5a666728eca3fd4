// A quartic lists 35 coefficients; a shorter list is a located error that says how many.
// expect error: error_poly_coefficients.pov:4:20: a poly of order 4 has 35 coefficients; the list ends after 3
#version 3.7;
quartic { <1, 2, 3 > }
