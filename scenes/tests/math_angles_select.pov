// radians degrees select.
// expect debug-matches-povray
#version 3.7;
#macro P(V) #debug concat("@@", str(V, 0, 9), "\n") #end
P(radians(180)) P(radians(-45)) P(degrees(pi / 2)) P(degrees(1))
P(select(-1, 10, 20)) P(select(0, 10, 20)) P(select(1, 10, 20))
P(select(-1, 10, 20, 30)) P(select(0, 10, 20, 30)) P(select(2, 10, 20, 30))
