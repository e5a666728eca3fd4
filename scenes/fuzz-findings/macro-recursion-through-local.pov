// ASan stack overflow before the 1000-deep macro limit: each macro level recurses directiveDeclare -> parseRValue -> invokeMacro
#macro M(N) #local Q = M(N+1); 1 #end
#declare Z = M(0);
