// defined() reads its identifier as #ifdef does: an array element (initialised or not, in range
// or not) may be asked about, and a macro's name is not called.
// expect debug-matches-povray
#version 3.7;
#declare Arr = array[3];
#declare Arr[1] = 5;
#macro M() 1 #end
#debug concat("@@", str(defined(Arr[1]), 0, 0), str(defined(Arr[0]), 0, 0), str(defined(M), 0, 0), str(defined(Nothing), 0, 0), str(defined(Arr), 0, 0), "\n")
#ifdef (Arr[2]) #debug "@@two\n" #else #debug "@@not two\n" #end
camera { location <0, 1, -3> look_at 0 }
