// interior: ior, fade_distance, fade_power, fade_color.
// expect: objects[0].material.interior.ior = 1.5
// expect: objects[0].material.interior.fade_distance = 2
// expect: objects[0].material.interior.fade_power = 1001
// expect: objects[0].material.interior.fade_color = [0.1, 0.2, 0.3]
// expect: objects[1].material.interior.ior = 1.33
#version 3.7;
sphere { 0, 1 interior { ior 1.5 fade_distance 2 fade_power 1001 fade_color rgb <0.1, 0.2, 0.3> } }
#declare Water = interior { ior 1.33 }
sphere { 0, 1 interior { Water } }
