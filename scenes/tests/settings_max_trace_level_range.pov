// max_trace_level beyond 256 is capped at 256 with a warning, as POV-Ray does (and one under 1
// is taken as 1: scenes/render/parse_as_povray.pov).
// expect: settings.max_trace_level = 256
// expect stderr: warning: the largest max_trace_level is 256; 256 is used
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 300 }
sphere { 0, 1 }
