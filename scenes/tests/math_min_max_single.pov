// POV-Ray's min() and max() accept a single argument (and return it).
// expect debug-matches-povray
#version 3.7;
#debug concat("@@", str(min(7), 0, 3), " ", str(max(-2.5), 0, 3), "\n")
