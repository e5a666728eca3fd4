// The object pattern is reported as the unsupported feature it is (here in a pigment).
// expect error: error_unsupported_object_pattern.pov:5:25: object pattern in a pigment
#version 3.7;
#declare Shape = sphere { 0, 1 }
sphere { 0, 1 pigment { object { Shape color rgb 0, color rgb 1 } } }
