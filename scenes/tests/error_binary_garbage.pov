// Binary garbage in a scene is rejected with a location.
// expect error: error_binary_garbage.pov:4:15: 0x01
#version 3.7;
sphere { 0, 1 ÿþ }
