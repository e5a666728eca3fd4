// float-to-integer cast of NaN (UB, -fsanitize=float-cast-overflow): a NaN index passes the range check in Interpreter::parseArrayIndex
#declare Inf = 1e308 * 10;
#declare NaN = Inf - Inf;
#declare A = array[3] {1, 2, 3}
#declare B = A[NaN];
