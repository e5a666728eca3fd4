// A cylinder camera's type is 1, 2, 3 or 4; anything else is a located error.
// expect error: error_camera_cylinder_type.pov:4:19: cylinder camera type must be 1, 2, 3 or 4
#version 3.7;
camera { cylinder 5 location <0, 1, -3> look_at 0 }
sphere { 0, 1 pigment { color rgb 1 } }
