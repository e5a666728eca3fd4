// sqrt pow exp log ln abs.
// expect debug-matches-povray
#version 3.7;
#macro P(V) #debug concat("@@", str(V, 0, 9), "\n") #end
P(sqrt(2)) P(sqrt(0)) P(sqrt(81))
P(pow(2, 10)) P(pow(2, -1)) P(pow(9, 0.5)) P(pow(-2, 3))
P(exp(1)) P(exp(-2)) P(exp(0))
P(log(100)) P(log(2))
P(ln(10)) P(ln(exp(3)))
P(abs(-3.5)) P(abs(2)) P(abs(0))
