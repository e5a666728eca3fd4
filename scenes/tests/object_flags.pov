// inverse, hollow, no_shadow, and "hollow off".
// expect: objects[0].inverse = true
// expect: objects[0].hollow = false
// expect: objects[1].hollow = true
// expect: objects[1].no_shadow = true
// expect: objects[1].inverse = false
// expect: objects[2].hollow = false
// expect: objects[3].hollow = true
#version 3.7;
sphere { 0, 1 inverse }
sphere { 0, 1 hollow no_shadow }
sphere { 0, 1 hollow off }
sphere { 0, 1 hollow on }
