// After a camera identifier only transforms may follow, as in POV-Ray ("No matching } in
// 'camera'"); camera { Cam translate x } is taken.
// expect error: error_camera_identifier_modifier.pov:7:14: expected a transform or '}' after a camera identifier, found 'angle'
#version 3.7;
global_settings { assumed_gamma 1 }
#declare Cam = camera { location <0, 3, -6> look_at 0 }
camera { Cam angle 30 }
sphere { 0, 1 }
