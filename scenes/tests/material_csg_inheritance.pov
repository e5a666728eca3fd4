// A CSG's texture goes to the children that have none; children with their
// own texture keep it.
// expect: objects[0].children[0].material.pigment.color = [0, 0, 1, 0, 0]
// expect: objects[0].children[1].material.pigment.color = [1, 0, 0, 0, 0]
// expect: objects[0].children[0].material.finish.phong = 1
// expect: objects[0].children[1].material.finish.phong = 0
// expect: objects[1].children[0].children[0].material.pigment.color = [0, 1, 0, 0, 0]
#version 3.7;
union {
  sphere { 0, 1 }
  sphere { x, 1 pigment { rgb <1, 0, 0> } }
  pigment { rgb <0, 0, 1> }
  finish { phong 1 }
}
difference {
  union { box { -1, 1 } }
  sphere { 0, 1.2 }
  texture { pigment { rgb <0, 1, 0> } }
}
