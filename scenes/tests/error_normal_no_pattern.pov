// A normal needs a pattern (POV-Ray stops with "No normal type given").
// expect error: error_normal_no_pattern.pov:6:33: the normal has no pattern (bumps, ripples, granite, ...)
#version 3.7;
camera { location -5 * z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
sphere { 0, 1 pigment { rgb 1 } normal { 0.5 scale 2 } }
