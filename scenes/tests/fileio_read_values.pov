// #read: numbers with signs, vectors of 2 to 5 components, strings with escapes, comments in the
// data, an array element; the token after each value is consumed whatever it is (so "7 8" reads 7 and loses 8);
// reading the last value closes the file (defined(F) turns false), and a read at the end leaves
// a new identifier undefined and an old one unchanged.
// expect debug-matches-povray
#version 3.7;
#fopen F "fileio_data/values.txt" read
#declare Arr = array[2] {0, 0}
#read (F, Arr[1], B, C)
#debug concat("@@", str(Arr[1], 0, 3), " ", str(B, 0, 3), " ", str(C, 0, 3), "\n")
#read (F, U, V, W)
#debug concat("@@", vstr(2, U, ",", 0, 1), " ", vstr(3, V, ",", 0, 1), " ", vstr(4, W, ",", 0, 1), "\n")
#read (F, Col, S, N1, N2, N3)
#debug concat("@@", vstr(5, Col, ",", 0, 2), " [", S, "] ", str(N1, 0, 0), " ", str(N2, 0, 0), " ", str(N3, 0, 0), "\n")
#debug concat("@@open after the last value: ", str(defined(F), 0, 0), "\n")
#fclose F // already closed at its end: accepted silently, as by POV-Ray
#fopen T "fileio_data/trailing_comma.txt" read
#declare Count = 0;
#while (defined(T))
  #read (T, Q)
  #declare Count = Count + 1;
  #debug concat("@@read ", str(Count, 0, 0), ": Q=", str(Q, 0, 0), " open=", str(defined(T), 0, 0), "\n")
#end
#fopen L "fileio_data/list.txt" read
#read (L, X1, X2, X3, Fresh)
#debug concat("@@", str(X1 + X2 + X3, 0, 0), " Fresh defined: ", str(defined(Fresh), 0, 0), " L open: ", str(defined(L), 0, 0), "\n")
