// normal blocks as POV-Ray parses them: the amount after the pattern (with or without a
// comma) or as bump_size, a normal identifier modified in place (its pattern and transform
// kept, its amount replaced), an object's normal on its texture's copy, a layered texture's
// normals, the default texture's normal for objects that name none, the texture's transforms
// moving the normal's pattern, and number_of_waves.
// expect: settings.number_of_waves = 4
// expect: objects[0].material.normal.type = "bumps"
// expect: objects[0].material.normal.amount = 0.25
// expect: objects[1].material.normal.type = "bumps"
// expect: objects[1].material.normal.amount = 0.75
// expect: objects[1].material.normal.transform = [[0.5,0,0,0],[0,0.5,0,0],[0,0,0.5,0],[0,0,0,1]]
// expect: objects[2].material.normal.type = "slope"
// expect: objects[2].material.normal.pattern.type = "granite"
// expect: objects[2].material.normal.amount = 0.5
// expect: objects[2].material.normal.pattern.transform = [[2,0,0,1],[0,2,0,0],[0,0,2,0],[0,0,0,1]]
// expect: objects[3].material.normal.type = "quilted"
// expect: objects[3].material.layers_below[0].normal.type = "dents"
// expect: objects[3].material.layers_below[0].normal.amount = 2
// expect: objects[4].material.normal.type = "wrinkles"
// expect: objects[4].material.normal.no_bump_scale = true
// expect: objects[5].material.normal.type = "normal_map"
// expect: objects[5].material.normal.normal_map[1].normal.type = "ripples"
// expect: objects[5].material.normal.normal_map[1].normal.no_bump_scale = true
// expect: objects[5].material.normal.slope_map = [[0, 0, 1], [1, 1, 0]]
#version 3.7;
global_settings { number_of_waves 4.9 }
camera { location -5 * z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
#declare N = normal { bumps, 0.75 scale 0.5 }
sphere { 0, 1 pigment { rgb 1 } normal { bumps 0.25 } }
sphere { 0, 1 pigment { rgb 1 } normal { N } }
sphere { 0, 1 texture { pigment { rgb 1 } normal { granite } } scale 2 translate x }
sphere { 0, 1 texture { pigment { rgb 1 } normal { dents bump_size 2 } } texture { pigment { rgbt 1 } normal { quilted control0 0.5 } } }
#default { normal { wrinkles no_bump_scale } }
sphere { 0, 1 pigment { rgb 1 } }
#default { normal { bumps } }
sphere { 0, 1 pigment { rgb 1 } normal { gradient x normal_map { [0 bumps] [1 ripples] } slope_map { [0 <0, 1>] [1 <1, 0>] } no_bump_scale } }
