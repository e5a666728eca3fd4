// Diagnostic quality: for a block that is never closed, the message should
// also say where the unclosed '{' was opened (here union's, at 7:7).
// expect error: error_unclosed_brace_names_opener.pov:10:1: '}'
// expect stderr: error_unclosed_brace_names_opener.pov:7:7
#version 3.7;
// the union's brace is the one left open
union {
  sphere { 0, 1 }
  box { 0, 1 }
