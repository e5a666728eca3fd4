// look_at keeps the lengths of direction, right and up.
// expect: camera.location = [0, 0, -5]
// expect: camera.direction = [2, 0, 0]
// expect: camera.right = [0, 0, -2]
// expect: camera.up = [0, 3, 0]
#version 3.7;
camera { location <0, 0, -5> direction <0, 0, 2> right x * 2 up y * 3 look_at <5, 0, -5> }
