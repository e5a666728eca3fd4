// Division by zero is an error at the '/'.
// expect error: error_division_by_zero.pov:5:16: division by zero
#version 3.7;
#declare Zero = 0;
#declare A = 1 / Zero;
