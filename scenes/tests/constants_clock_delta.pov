// Outside an animation POV-Ray's clock_delta is 0 (clock 0, clock_on false).
// expect debug-matches-povray
// expect debug: @@0.000 0.000 0.000
#version 3.7;
#debug concat("@@", str(clock, 0, 3), " ", str(clock_delta, 0, 3), " ", str(clock_on, 0, 3), "\n")
