// A poly's order must lie in 2 .. 35 (POV-Ray's range); orders 3 to 15 are supported.
// expect error: error_poly_order.pov:4:8: the order of a poly must lie in 2 .. 35
#version 3.7;
poly { 40, <1, 2, 3> }
