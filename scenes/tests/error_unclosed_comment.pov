// A block comment that never ends is reported where it starts.
// expect error: error_unclosed_comment.pov:5:17: comment
#version 3.7;
sphere { 0, 1 }
sphere { 0, 2 } /* this comment
never ends
