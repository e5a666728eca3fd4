// Camera transforms are applied after look_at, wherever they are written:
// look_at is aimed from <0,0,-5>, then the whole camera moves up by 3.
// expect: camera.location = [0, 3, -5]
// expect: camera.direction = [0, 0, 1]
// expect: camera.up = [0, 1, 0]
#version 3.7;
camera { location <0, 0, -5> translate <0, 3, 0> look_at <0, 0, 0> }
