// #undef removes a declaration; #ifdef/#ifndef see it.
// expect debug-matches-povray
#version 3.7;
#declare A = 1;
#ifdef (A) #debug "@@A defined\n" #end
#undef A
#ifdef (A) #debug "@@A still defined\n" #else #debug "@@A gone\n" #end
#ifndef (A) #debug "@@ifndef A\n" #end
#declare A = "back";
#debug concat("@@", A, "\n")
#ifndef (Never) #debug "@@Never undefined\n" #else #debug "@@wrong\n" #end
