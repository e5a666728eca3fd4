// A normal pattern pencil does not implement (facets, average, the tiled patterns with their
// normal lists, image-based bump_map) is reported as unsupported by name where an object uses it.
// expect error: error_normal_unsupported.pov:7:42: unsupported feature 'facets in a normal'
#version 3.7;
camera { location -5 * z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
sphere { 0, 1 pigment { rgb 1 } normal { facets 0.5 } }
