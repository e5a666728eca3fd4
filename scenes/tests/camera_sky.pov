// sky tilts the camera: right = normalize(sky x dir) * 1.33 = <1,-1,0>/sqrt2 * 1.33,
// up = normalize(dir x right) = <1,1,0>/sqrt2.
// expect: camera.direction = [0, 0, 1]
// expect: camera.right = [0.9404520189781082, -0.9404520189781082, 0]
// expect: camera.up = [0.7071067811865475, 0.7071067811865475, 0]
// expect: camera.sky = [1, 1, 0]
#version 3.7;
camera { location <0, 0, -5> sky <1, 1, 0> look_at <0, 0, 0> }
