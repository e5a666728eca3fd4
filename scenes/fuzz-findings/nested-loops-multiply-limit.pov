// hang: the iteration limit is per loop, so nested loops multiply it (10M x 10M iterations); no total budget
#while (1)
#declare J = 0;
#while (J < 1000000) #declare J = J + 1; #end
#end
