// material { texture { } interior { } } and a declared material.
// expect: objects[0].material.pigment.color = [0, 1, 0, 0, 0]
// expect: objects[0].material.interior.ior = 1.2
// expect: objects[1].material.finish.phong = 0.5
// expect: objects[1].material.interior.ior = 1.2
#version 3.7;
#declare M = material { texture { pigment { rgb <0, 1, 0> } finish { phong 0.5 } } interior { ior 1.2 } }
sphere { 0, 1 material { texture { pigment { rgb <0, 1, 0> } } interior { ior 1.2 } } }
sphere { 0, 1 material { M } }
