// clipped_by keeps its own object list.
// expect: len(objects) = 1
// expect: objects[0].type = "sphere"
// expect: len(objects[0].clipped_by) = 1
// expect: objects[0].clipped_by[0].type = "plane"
// expect: objects[0].clipped_by[0].normal = [0, 1, 0]
// expect: count(plane) = 0
#version 3.7;
sphere { 0, 1 clipped_by { plane { y, 0 } } }
