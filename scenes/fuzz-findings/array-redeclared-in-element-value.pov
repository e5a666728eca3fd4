// heap-use-after-free in Interpreter::assignArrayElement: the assigned value redeclares the array
#declare A = array[3];
#declare A[0] = #declare A = 1; 5;
