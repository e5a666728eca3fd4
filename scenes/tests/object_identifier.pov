// object { Id } copies a declared object; modifiers apply to the copy only.
// expect: len(objects) = 3
// expect: objects[0].type = "sphere"
// expect: objects[0].radius = 2
// expect: objects[0].transform = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]
// expect: objects[1].transform = [[1,0,0,5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]
// expect: objects[2].type = "union"
// expect: objects[2].children[1].type = "box"
// expect: objects[2].transform = [[3,0,0,0],[0,3,0,0],[0,0,3,0],[0,0,0,1]]
// children carry the world transform too (POV-Ray transforms CSG children)
// expect: objects[2].children[0].transform = [[3,0,0,0],[0,3,0,0],[0,0,3,0],[0,0,0,1]]
#version 3.7;
#declare Ball = sphere { <0, 0, 0>, 2 }
#declare Pair = union { object { Ball } box { 0, 1 } }
object { Ball }
// the translated copy
object { Ball translate x * 5 }
object { Pair scale 3 }
