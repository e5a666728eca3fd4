// spotlight defaults: radius 30, falloff 45, tightness 0; point_at is
// transformed with the light.
// expect: len(lights) = 2
// expect: lights[0].type = "spotlight"
// expect: lights[0].radius = 30
// expect: lights[0].falloff = 45
// expect: lights[0].tightness = 0
// expect: lights[0].point_at = [0, 0, 0]
// expect: lights[1].type = "spotlight"
// expect: lights[1].radius = 10
// expect: lights[1].falloff = 20
// expect: lights[1].tightness = 5
// expect: lights[1].position = [1, 10, 0]
// expect: lights[1].point_at = [1, 0, 0]
#version 3.7;
light_source { <0, 10, 0> color rgb 1 spotlight point_at <0, 0, 0> }
light_source { <0, 10, 0> color rgb 1 spotlight radius 10 falloff 20 tightness 5 point_at <0, 0, 0> translate x }
