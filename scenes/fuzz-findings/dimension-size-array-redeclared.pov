// type confusion (UBSan misaligned member access) in callBuiltin dimension_size: the dimension expression redeclares the array
#declare A = array[3];
#declare N = dimension_size(A, #declare A = 1; 1);
