// matrix <...> (rows are images of x, y, z, then the translation),
// declared transforms, and transform { T inverse }.
// expect: objects[0].transform = [[1,2,0,5],[0,1,0,6],[0,0,1,7],[0,0,0,1]]
// expect: objects[1].transform = [[2,0,0,1],[0,2,0,0],[0,0,2,0],[0,0,0,1]]
// expect: objects[2].transform = [[0.5,0,0,-0.5],[0,0.5,0,0],[0,0,0.5,0],[0,0,0,1]]
// expect: objects[3].transform = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]
// expect: objects[4].transform = [[2,0,0,1],[0,2,0,0],[0,0,2,0],[0,0,0,1]]
#version 3.7;
#declare Tr = transform { scale 2 translate x }
box { 0, 1 matrix <1, 0, 0, 2, 1, 0, 0, 0, 1, 5, 6, 7> }
box { 0, 1 transform Tr }
box { 0, 1 transform { Tr inverse } }
box { 0, 1 transform Tr transform { Tr inverse } }
#declare Tr2 = transform { Tr }
box { 0, 1 transform { Tr2 } }
