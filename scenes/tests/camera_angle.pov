// angle sets |direction| = 0.5 * |right| / tan(angle / 2), applied before
// look_at whatever the order in the source (POV-Ray >= 3.5 rules).
// -w320 -h240
// expect: camera.location = [0, 0, -1]
// expect: camera.direction = [0, 0, 0.66666666666666663]
// expect: camera.right = [1.3333333333333333, 0, 0]
#version 3.7;
camera { look_at <0, 0, 1> angle 90 location <0, 0, -1> right x * image_width / image_height }
