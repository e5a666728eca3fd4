// an average pigment needs a pigment_map (POV-Ray: "Average must have map").
// expect error: pattern_error_average.pov:4:15: an average pigment needs a pigment_map
#version 3.7;
sphere { 0, 1 pigment { average } }
