// Macros: parameters, locals, return values, recursion, by-reference params.
// expect debug-matches-povray
#version 3.7;
#macro P(N, V) #debug concat("@@", N, "=", str(V, 0, 3), "\n") #end
#macro Add(A, B) (A + B) #end
#macro Fact(N) #if (N <= 1) #local R = 1; #else #local R = N * Fact(N - 1); #end R #end
#macro Fib(N)
  #if (N < 2) #local R = N; #else #local R = Fib(N - 1) + Fib(N - 2); #end
  R
#end
#macro Inc(V) #declare V = V + 1; #end
#macro SetTo(Out, Val) #declare Out = Val; #end
#macro Twice(V) 2 * V #end
P("add", Add(2, 3) * 2)
P("fact", Fact(6))
P("fib", Fib(10))
#declare C = 5;
Inc(C)
Inc(C)
P("by ref", C)
#declare Target = 0;
SetTo(Target, 42)
P("out param", Target)
P("precedence", Twice(1 + 2))
#macro Vec(A) <A, A * 2, A * 3> #end
#debug concat("@@", vstr(3, Vec(2), ",", 0, 1), "\n")
#macro Str(S) concat("<", S, ">") #end
#debug concat("@@", Str("hi"), "\n")
