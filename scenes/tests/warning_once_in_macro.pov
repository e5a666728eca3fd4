// A warning raised at one place is shown once, however often that place runs, with the macro
// call that led there. The exact text is in warning_once_in_macro.stderr.
// expect warning: warning_once_in_macro.pov:7:14: warning: normalizing a zero-length vector gives <0,0,0>
#version 3.7;
#macro Unit(V)
  // Called four times from the loop below; the warning is printed for the first call only.
  #local N = vnormalize(V);
  N
#end
#for (I, 0, 3)
  #declare D = Unit(<0, 0, 0>);
#end
