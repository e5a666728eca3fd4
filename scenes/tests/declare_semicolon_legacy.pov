// Under #version 3.1 the ';' after a float #declare may be left out.
// expect: len(objects) = 1
// expect: objects[0].radius = 3
#version 3.1;
#declare A = 1 + 2
sphere { 0, A }
