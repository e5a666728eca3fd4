// Layered textures: texture blocks in a row (on an object, in a declaration, in a material)
// stack, the last written on top; layers_below lists the others, nearest the top first. A
// pigment on the object replaces the top layer's; transforms move every layer.
// expect: objects[0].material.pigment.color = [0,0,0,0,0.5]
// expect: len(objects[0].material.layers_below) = 1
// expect: objects[0].material.layers_below[0].pigment.color = [1,1,1,0,0]
// expect: objects[1].material.pigment.color = [0,0,1,0,0.2]
// expect: objects[1].material.layers_below[0].pigment.color = [0,0,0,0,0.5]
// expect: objects[1].material.layers_below[1].pigment.color = [1,1,1,0,0]
// expect: objects[1].material.layers_below[1].pigment.transform = [[2,0,0,-0.8],[0,2,0,0],[0,0,2,8],[0,0,0,1]]
// expect: objects[1].material.pigment.transform = [[2,0,0,-0.8],[0,2,0,0],[0,0,2,8],[0,0,0,1]]
// expect: objects[2].material.pigment.color = [1,0,0,0,0]
// expect: objects[2].material.layers_below[0].pigment.color = [1,1,1,0,0]
// expect: objects[2].material.finish.diffuse = 0.3
// expect: objects[3].material.layers_below[0].pigment.color = [0,1,0,0,0]
// expect: objects[3].material.pigment.color = [1,0,0,0,0.5]
#version 3.7;
#declare T = texture { pigment { rgb 1 } } texture { pigment { rgbt <0, 0, 0, 0.5> } }
light_source { <-5, 5, -5> rgb 1 }
sphere { <-2.4, 0, 8>, 1 texture { T } }
sphere { 0, 0.5 texture { T } texture { pigment { rgbt <0, 0, 1, 0.2> } } scale 2 translate <-0.8, 0, 8> }
sphere { <0.8, 0, 8>, 1 texture { T finish { diffuse 0.3 } } pigment { rgb <1, 0, 0> } }
sphere { <2.4, 0, 8>, 1 material { texture { pigment { rgb <0, 1, 0> } } texture { pigment { rgbt <1, 0, 0, 0.5> } } } }
