// A '{' that is never closed: reported at the end of the input (line 8,
// after the last newline), where a '}' was expected.
// expect error: error_unclosed_brace.pov:8:1: '}'
#version 3.7;
union {
  sphere { 0, 1 }
  box { 0, 1 }
