// The camera type comes before the camera's modifiers, as POV-Ray reads it (Parse_Camera):
// a type keyword after one is a parse error there too.
// expect error: error_camera_type_after_modifier.pov:6:40: the camera type 'fisheye' must come first in the camera, before its modifiers
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -6> look_at 0 fisheye }
sphere { 0, 1 }
