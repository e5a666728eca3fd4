// vstr() given a plain float: POV-Ray fills only the first component
// (the float is not promoted to <5,5,5> here), and so must pencil.
// expect debug-matches-povray
#version 3.7;
#debug concat("@@", vstr(3, 5, ",", 0, 3), "\n")
#debug concat("@@", vstr(2, 1.5, ",", 0, 3), "\n")
