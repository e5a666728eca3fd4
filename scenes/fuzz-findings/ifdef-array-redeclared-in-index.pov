// type confusion (UBSan misaligned member access) in Interpreter::directiveIfdef: the index expression redeclares the array
#declare A = array[3];
#ifdef (A[#declare A = 1; 0]) #end
