// #declare vs #local: #local in a macro is private, #declare inside a macro
// sets the global; a #local at top level acts on the file's scope.
// expect debug-matches-povray
#version 3.7;
#macro P(N, V) #debug concat("@@", N, "=", str(V, 0, 3), "\n") #end
#declare A = 1;
#declare B = 2;
#macro M(X)
  #local A = 100 + X;
  P("inner A", A)
  #declare B = 200 + X;
  #local C = 5;
  P("inner C", C)
#end
M(1)
P("A", A)
P("B", B)
#ifdef (C) P("C leaked", C) #else #debug "@@C undefined\n" #end
#local D = 7;
P("D", D)
#declare D = 8;
P("D", D)
#macro Shadow()
  #local A = 50;
  #declare A = A + 1;
  P("shadowed A", A)
#end
Shadow()
P("global A", A)
