// Trigonometric functions.
// expect debug-matches-povray
#version 3.7;
#macro P(V) #debug concat("@@", str(V, 0, 9), "\n") #end
P(sin(0.5)) P(sin(-pi / 2))
P(cos(1.2)) P(cos(pi))
P(tan(0.3)) P(tan(-1))
P(asin(0.5)) P(asin(-1))
P(acos(0.25)) P(acos(-1))
P(atan(2)) P(atan(-0.5))
P(atan2(1, 1)) P(atan2(-1, -1)) P(atan2(0, -1)) P(atan2(3, 0))
P(sinh(0.5)) P(cosh(0.5)) P(tanh(0.5))
P(asinh(1)) P(acosh(2)) P(atanh(0.5))
