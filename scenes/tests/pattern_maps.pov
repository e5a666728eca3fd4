// color_map entries (new and old style, duplicates dropped), a declared map, default maps and
// pigment_map entries as JSON.
// expect: objects[0].material.pigment.type = "gradient"
// expect: objects[0].material.pigment.color_map = [[0, 1, 0, 0, 0, 0], [0.5, 0, 0, 1, 0, 0], [1, 0, 1, 0, 0, 0]]
// expect: objects[1].material.pigment.color_map = [[0.25, 1, 1, 1, 0, 0], [0.75, 0, 0, 0, 0, 0.5]]
// expect: objects[2].material.pigment.type = "bozo"
// expect: objects[2].material.pigment.color_map[5] = [0.800000011920929, 1, 0, 0, 0, 0]
// expect: objects[3].material.pigment.pigment_map[1][1].type = "checker"
#version 3.7;
#declare M = color_map { [0.25 rgb 1] [0.25 rgb 1] [0.75 rgbt <0, 0, 0, 0.5>] }
sphere { 0, 1 pigment { gradient y color_map { [0 0.5 color rgb x color rgb z] [1 rgb y] } } }
sphere { 0, 1 pigment { onion color_map { M } } }
sphere { 0, 1 pigment { bozo } }
sphere { 0, 1 pigment { radial pigment_map { [0 rgb 1] [1 checker rgb 0 rgb 1] } } }
