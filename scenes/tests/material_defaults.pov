// POV-Ray 3.7 default texture: black pigment, finish ambient 0.1 diffuse 0.6
// brilliance 1 phong 0 phong_size 40 specular 0 roughness 0.05, no reflection;
// an interior, when given, defaults to ior 1 and no fading.
// expect: objects[0].material.pigment.type = "solid"
// expect: objects[0].material.pigment.color = [0, 0, 0, 0, 0]
// expect: objects[0].material.finish.ambient = [0.1, 0.1, 0.1]
// expect: objects[0].material.finish.emission = [0, 0, 0]
// expect: objects[0].material.finish.diffuse = 0.6
// expect: objects[0].material.finish.brilliance = 1
// expect: objects[0].material.finish.phong = 0
// expect: objects[0].material.finish.phong_size = 40
// expect: objects[0].material.finish.specular = 0
// expect: objects[0].material.finish.roughness = 0.05
// expect: objects[0].material.finish.metallic = 0
// expect: objects[0].material.finish.reflection = {"min": [0, 0, 0], "max": [0, 0, 0], "fresnel": false, "falloff": 1, "exponent": 1, "metallic": 0}
// expect: objects[0].material.finish.conserve_energy = false
// expect: objects[1].material.interior = {"ior": 1, "fade_distance": 0, "fade_power": 0, "fade_color": [0, 0, 0]}
#version 3.7;
sphere { 0, 1 }
sphere { 0, 1 interior { } }
