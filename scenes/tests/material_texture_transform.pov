// Object transforms after a texture also move the texture; transforms
// before it do not.
// expect: objects[0].material.pigment.transform = [[2,0,0,0],[0,2,0,0],[0,0,2,0],[0,0,0,1]]
// expect: objects[1].material.pigment.transform = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]
// expect: objects[1].transform = [[2,0,0,0],[0,2,0,0],[0,0,2,0],[0,0,0,1]]
#version 3.7;
sphere { 0, 1 pigment { checker } scale 2 }
sphere { 0, 1 scale 2 pigment { checker } }
