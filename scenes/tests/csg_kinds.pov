// union, intersection, difference and merge with their children in order.
// expect: len(objects) = 4
// expect: objects[0].type = "union"
// expect: len(objects[0].children) = 2
// expect: objects[0].children[0].type = "sphere"
// expect: objects[0].children[1].type = "box"
// expect: objects[1].type = "intersection"
// expect: objects[1].children[1].type = "cylinder"
// expect: objects[2].type = "difference"
// expect: len(objects[2].children) = 4
// expect: objects[2].children[2].location = "csg_kinds.pov:21:21"
// expect: objects[3].type = "merge"
// expect: objects[3].children[0].children[0].type = "cone"
// expect: count(sphere) = 6
// expect: count(union) = 2
#version 3.7;
union { sphere { 0, 1 } box { 0, 1 } }
intersection { sphere { 0, 1 } cylinder { -x, x, 0.5 } }
difference {
  box { -1, 1 }
  sphere { 0, 1.2 } sphere { x, 0.2 } sphere { y, 0.2 }
}
merge { union { cone { 0, 1, y, 0 } } sphere { 0, 1 } }
