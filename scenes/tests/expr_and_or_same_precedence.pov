// In POV-Ray & and | share one precedence level and group left to right:
// (1 | 0 & 0) is ((1 | 0) & 0) = 0, not 1 | (0 & 0) = 1.
// expect debug-matches-povray
// expect debug: @@0.000
// expect debug: @@1.000
#version 3.7;
#debug concat("@@", str((1 | 0 & 0), 0, 3), "\n")
#debug concat("@@", str((0 & 0 | 1), 0, 3), "\n")
