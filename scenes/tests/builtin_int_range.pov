// int(), div() and seed() convert as C's (int) does on POV-Ray's x86-64 build: toward zero,
// INT_MIN for values outside int's range, and no negative zero.
// expect debug-matches-povray
#version 3.7;
#debug concat("@@", str(int(1e10), 0, 0), " ", str(int(-3e9), 0, 0), " ", str(div(1e10, 1), 0, 0), " ", str(int(2147483647.5), 0, 0), " ", str(int(-2147483648.9), 0, 0), "\n")
#debug concat("@@", str(int(-0.5), 0, 1), " ", str(div(-0.5, 1), 0, 1), " ", str(int(-7.9), 0, 1), "\n")
#declare R1 = seed(1e12);
#declare R2 = seed(-2147483649);
#declare R3 = seed(-7);
#debug concat("@@", str(rand(R1), 0, 9), " ", str(rand(R2), 0, 9), " ", str(rand(R3), 0, 9), "\n")
#declare F = function(x) { int(x) }
#debug concat("@@", str(F(5e9), 0, 0), "\n")
camera { location <0, 1, -3> look_at 0 }
