// Strings compare in an expression as strcmp orders them, as POV-Ray 3.7 compares them.
// expect debug-matches-povray
#version 3.7;
#declare S = "abc";
#debug concat("@@", str(("a" < "b"), 0, 0), str(("abc" = S), 0, 0), str((S != "abd"), 0, 0), str((concat(S, "d") >= "abcd"), 0, 0), str(("b" <= "a"), 0, 0), str(("B" > "a"), 0, 0), "\n")
#if (S = "abc") #debug "@@equal\n" #end
#if (S < "abd" & strlen(S) = 3) #debug "@@less and three\n" #end
camera { location <0, 1, -3> look_at 0 }
