// float-to-int cast overflow (UB, -fsanitize=float-cast-overflow) in str(); same pattern in vstr, substr, chr, seed, rand, bitwise_and, dimension_size, #ifdef index, internal(), array size message
#declare S = str(1, 1e10, 2);
