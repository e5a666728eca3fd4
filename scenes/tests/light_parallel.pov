// parallel light: position and point_at give the direction.
// expect: lights[0].type = "parallel"
// expect: lights[0].position = [0, 100, 0]
// expect: lights[0].point_at = [0, 0, 0]
#version 3.7;
light_source { <0, 100, 0> color rgb 1 parallel point_at <0, 0, 0> }
