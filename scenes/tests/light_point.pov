// A point light with defaults, one shadowless, one translated.
// expect: len(lights) = 3
// expect: lights[0].type = "point"
// expect: lights[0].position = [1, 2, 3]
// expect: lights[0].color = [1, 0.5, 0.25]
// expect: lights[0].shadowless = false
// expect: lights[0].fade_distance = 0
// expect: lights[0].fade_power = 0
// expect: lights[1].shadowless = true
// expect: lights[1].color = [2, 2, 2]
// expect: lights[2].position = [10, 0, 1]
// expect: lights[2].fade_distance = 5
// expect: lights[2].fade_power = 2
#version 3.7;
light_source { <1, 2, 3> color rgb <1, 0.5, 0.25> }
light_source { <0, 0, 0>, rgb 1 * 2 shadowless }
light_source { <0, 0, 1> rgb 1 translate x * 10 fade_distance 5 fade_power 2 }
