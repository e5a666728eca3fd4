// Finish keywords.
// expect: objects[0].material.finish.ambient = [0.2, 0.3, 0.4]
// expect: objects[0].material.finish.diffuse = 0.8
// expect: objects[0].material.finish.brilliance = 2
// expect: objects[0].material.finish.phong = 0.9
// expect: objects[0].material.finish.phong_size = 60
// expect: objects[0].material.finish.specular = 0.5
// expect: objects[0].material.finish.roughness = 0.01
// expect: objects[0].material.finish.metallic = 1
// expect: objects[0].material.finish.conserve_energy = true
// expect: objects[0].material.finish.emission = [0.5, 0.5, 0.5]
// expect: objects[1].material.finish.ambient = [0.3, 0.3, 0.3]
// expect: objects[1].material.finish.reflection.min = [0.5, 0.5, 0.5]
// expect: objects[1].material.finish.reflection.max = [0.5, 0.5, 0.5]
// expect: objects[2].material.finish.reflection.min = [0.1, 0.1, 0.1]
// expect: objects[2].material.finish.reflection.max = [0.9, 0.8, 0.7]
// expect: objects[2].material.finish.reflection.fresnel = true
// expect: objects[2].material.finish.reflection.falloff = 2
// expect: objects[2].material.finish.reflection.exponent = 0.5
// expect: objects[2].material.finish.reflection.metallic = 1
// expect: objects[3].material.finish.metallic = 0.25
#version 3.7;
sphere { 0, 1 finish { ambient rgb <0.2, 0.3, 0.4> diffuse 0.8 brilliance 2 phong 0.9 phong_size 60
                      specular 0.5 roughness 0.01 metallic conserve_energy emission 0.5 } }
sphere { 0, 1 finish { ambient 0.3 reflection 0.5 } }
sphere { 0, 1 finish { reflection { 0.1, rgb <0.9, 0.8, 0.7> fresnel falloff 2 exponent 0.5 metallic } } }
sphere { 0, 1 finish { metallic 0.25 } }
