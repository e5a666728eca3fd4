// cylinder and cone, closed and open.
// expect: len(objects) = 4
// expect: objects[0].type = "cylinder"
// expect: objects[0].base = [0, 0, 0]
// expect: objects[0].cap = [0, 2, 0]
// expect: objects[0].radius = 0.5
// expect: objects[0].open = false
// expect: objects[1].open = true
// expect: objects[2].type = "cone"
// expect: objects[2].base = [0, 0, 0]
// expect: objects[2].base_radius = 1
// expect: objects[2].cap = [0, 3, 0]
// expect: objects[2].cap_radius = 0.25
// expect: objects[2].open = false
// expect: objects[3].open = true
// expect: objects[3].cap_radius = 0
#version 3.7;
cylinder { <0, 0, 0>, <0, 2, 0>, 0.5 }
cylinder { <0, 0, 0>, <0, 2, 0>, 0.5 open }
cone { <0, 0, 0>, 1, <0, 3, 0>, 0.25 }
cone { <1, 0, 0>, 1, <1, 3, 0>, 0 open }
