// #write: strings as they are, a float as %g, a vector as <%g,...> and a space; commas between
// items are optional; append adds to the file; then the file is read back. The test rewrites
// fileio_write_roundtrip.txt (in the working directory, which POV-Ray's policy lets a scene write)
// with the same text each run. A line without a final comma would lose the first token of the
// next line: POV-Ray consumes one token after each value read, whatever it is.
// expect debug-matches-povray
#version 3.7;
#declare Name = "written";
#fopen Out "fileio_write_roundtrip.txt" write
#write (Out, "\"", Name, "\",", 1/3, ",", 1e20, ",", -0.000001234, ",", 100000, ",", 1234567, ",\n")
#write (Out <1, 2>, ",", <1/4, 2, 3>, "," <1, 2, 3, 4> "," <1, 0, 0, 0.5, 0.25> ",\n")
#write (Out, str(pi, 0, 5), ",", vstr(2, <1, 2>, ",", 0, 1), ",", concat("\"a", "b\""), ",\n")
#fclose Out
#fopen Out "fileio_write_roundtrip.txt" append
#write (Out, 42, "\n")
#fclose Out
#fopen In "fileio_write_roundtrip.txt" read
#read (In, S, Third, Big, Small, Int5, Int7)
#debug concat("@@", S, " ", str(Third, 0, 6), " ", str(Big, 0, 0), " ", str(Small * 1e9, 0, 0), " ", str(Int5, 0, 0), " ", str(Int7, 0, 0), "\n")
#read (In, UV, V3, V4)
#debug concat("@@", vstr(2, UV, ",", 0, 0), " ", vstr(3, V3, ",", 0, 3), " ", vstr(4, V4, ",", 0, 0), "\n")
#read (In, V5, Pi)
#debug concat("@@", vstr(5, V5, ",", 0, 2), " ", str(Pi, 0, 5), "\n")
#read (In, P1, P2, Ab, Last)
#debug concat("@@", str(P1 + P2, 0, 1), " ", Ab, " ", str(Last, 0, 0), " open: ", str(defined(In), 0, 0), "\n")
