// rotate y*90 turns the camera: the points agree with vrotate in POV-Ray.
// expect debug-matches-povray
// expect: camera.location = [-5, 0, 0]
// expect: camera.direction = [1, 0, 0]
// expect: camera.right = [0, 0, -1.33]
// expect: camera.up = [0, 1, 0]
#version 3.7;
#debug concat("@@", vstr(3, vrotate(<0, 0, -5>, y * 90), ",", 0, 6), "\n")
#debug concat("@@", vstr(3, vrotate(<1.33, 0, 0>, y * 90), ",", 0, 6), "\n")
camera { location <0, 0, -5> look_at <0, 0, 0> rotate y * 90 }
