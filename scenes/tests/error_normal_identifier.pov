// A normal block may start with a normal identifier and nothing else of another kind.
// expect error: error_normal_identifier.pov:7:42: expected a normal identifier, but 'P' is a pigment
#version 3.7;
camera { location -5 * z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
#declare P = pigment { rgb 1 }
sphere { 0, 1 pigment { rgb 1 } normal { P } }
