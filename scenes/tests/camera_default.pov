// Without a camera statement POV-Ray's default camera is used.
// expect: camera.location = [0, 0, 0]
// expect: camera.direction = [0, 0, 1]
// expect: camera.up = [0, 1, 0]
// expect: camera.right = [1.33, 0, 0]
// expect: camera.sky = [0, 1, 0]
#version 3.7;
sphere { 0, 1 }
