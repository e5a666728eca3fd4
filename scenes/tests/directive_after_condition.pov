// A directive written right after the condition of #if, #elseif or #while, or after the value
// of #switch or #case, belongs to the block that directive opens (or to its skipped branch):
// it must not run while the expression parser looks one token past the closing parenthesis
// (it ran early and acted on the enclosing block: a #break left the enclosing loop, an #else
// or #end closed the enclosing #if). A condition calling a macro still reads past the macro's
// own #end.
// expect debug-matches-povray
#version 3.7;
#for (I, 0, 5)
  #debug concat("@@for ", str(I, 0, 0), "\n")
  #if (I = 3) #break #end
#end
#switch (1)
  #case (1)
    #if (0) #break #end
    #debug "@@case 1 body\n"
  #break
  #case (2)
    #debug "@@case 2 body\n"
#end
#if (1)
  #if (0) #else #debug "@@inner else\n" #end
  #debug "@@after inner\n"
#end
#for (I, 0, 2)
  #if (0) #elseif (1) #debug concat("@@elseif ", str(I, 0, 0), "\n") #end
#end
#for (I, 0, 2)
  #while (1) #break #end
  #debug concat("@@after while ", str(I, 0, 0), "\n")
#end
#declare N = 0;
#while (N < 3) #if (N = 1) #debug "@@one\n" #end
  #declare N = N + 1;
#end
#switch (2)
  #case (2)
    #switch (5) #case (5) #debug "@@inner case 5\n" #break #end
    #debug "@@outer case 2\n"
  #break
#end
#macro One() 1 #end
#if (One() + 1 = 2) #debug "@@macro in a condition\n" #end
#switch (One()) #case (One()) #debug "@@macro in a case\n" #break #end
