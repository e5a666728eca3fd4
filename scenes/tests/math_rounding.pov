// min max mod int floor ceil, including negative operands.
// expect debug-matches-povray
#version 3.7;
#macro P(V) #debug concat("@@", str(V, 0, 9), "\n") #end
P(min(3, 1, 2)) P(max(3, 1, 2)) P(min(-1, 4)) P(max(-1.5, -2.5))
P(max(2, 9, 4, 8))
P(mod(7, 3)) P(mod(-7, 3)) P(mod(7, -3)) P(mod(5.5, 2))
P(int(2.7)) P(int(-2.7)) P(int(3))
P(floor(2.7)) P(floor(-2.7)) P(floor(-3))
P(ceil(2.2)) P(ceil(-2.2)) P(ceil(4))
P(div(7, 2)) P(div(-7, 2))
