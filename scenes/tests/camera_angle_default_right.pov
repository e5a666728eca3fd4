// angle 60 with the default right (1.33): |direction| = 0.665 / tan(30 deg).
// expect: camera.direction = [0, 0, 1.1518137870333036]
// expect: camera.right = [1.33, 0, 0]
#version 3.7;
camera { angle 60 }
