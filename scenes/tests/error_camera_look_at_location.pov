// A look_at within 1e-5 of the camera's location is refused, as POV-Ray 3.7 refuses it (the
// squared distance under its EPSILON of 1e-10), though the points are not equal.
// expect error: error_camera_look_at_location.pov:5:1: camera location and look_at must be different
#version 3.7;
camera { location <0, 0.6, -5> * 1e-7 look_at <0, 0.3, 0> * 1e-7 angle 50 }
sphere { 0, 1 pigment { color rgb 1 } }
