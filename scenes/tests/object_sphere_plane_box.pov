// sphere, plane and box with their fields as written.
// expect: len(objects) = 3
// expect: objects[0].type = "sphere"
// expect: objects[0].location = "object_sphere_plane_box.pov:15:1"
// expect: objects[0].center = [1, 2, 3]
// expect: objects[0].radius = 0.5
// expect: objects[1].type = "plane"
// expect: objects[1].normal = [0, 1, 0]
// expect: objects[1].distance = -1
// expect: objects[2].type = "box"
// expect: objects[2].corner1 = [-1, -2, -3]
// expect: objects[2].corner2 = [1, 2, 3]
// expect: objects[0].transform = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]
#version 3.7;
sphere { <1, 2, 3>, 0.5 }
plane { y, -1 }
box { <-1, -2, -3>, <1, 2, 3> }
