// String functions; values come from real POV-Ray.
// expect debug-matches-povray
#version 3.7;
#macro S(T) #debug concat("@@", T, "\n") #end
#macro P(V) #debug concat("@@", str(V, 0, 6), "\n") #end
S(concat("ab", "cd", "", "e"))
S(str(3.14159, 0, 2))
S(str(2.5, 8, 3))
S(str(-2.5, 0, 0))
S(str(7, -5, 1))
S(str(1234.5678, 0, -1))
S(str(0.000123, 0, 5))
P(strcmp("abc", "abd")) P(strcmp("b", "a")) P(strcmp("same", "same"))
P(strlen("")) P(strlen("hello world"))
S(substr("abcdefgh", 3, 4))
S(substr("abc", 1, 3))
S(chr(65)) S(concat(chr(104), chr(105)))
P(val("42.5")) P(val("-1e3")) P(val("  7"))
S(vstr(3, <1, 2, 3>, ", ", 0, 1))
S(vstr(2, <0.5, -0.25>, ";", 5, 2))
S(strupr("MiXeD 123")) S(strlwr("MiXeD 123"))
S(concat("tab\there", "|q\"uote"))
S(concat("back\\slash"))
#declare Name = "scene";
S(concat(Name, "_", str(strlen(Name), 0, 0)))
