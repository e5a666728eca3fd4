// heap-use-after-free in Interpreter::parseArrayIndex via assignArrayElement: the index expression redeclares the array
#declare A = array[3];
#declare A[#declare A = 1; 0] = 5;
