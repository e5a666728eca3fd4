// look_at: direction = |direction| * normalize(look_at - location),
// right = |right| * normalize(sky x direction), up = direction x right.
// From <5,0,0> towards the origin: right = y x -x = +z.
// expect: camera.location = [5, 0, 0]
// expect: camera.direction = [-1, 0, 0]
// expect: camera.right = [0, 0, 1.33]
// expect: camera.up = [0, 1, 0]
#version 3.7;
camera { location <5, 0, 0> look_at <0, 0, 0> }
