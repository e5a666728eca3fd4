// POV-Ray converts srgb colours into the working gamma, so it refuses them until assumed_gamma
// is known.
// expect error: error_srgb_before_assumed_gamma.pov:5:14: sRGB colours cannot be parsed before assumed_gamma
#version 3.7;
#declare C = srgb 0.5;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { C } }
