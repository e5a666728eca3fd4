// A layered declaration used as one block of an object's layered texture keeps all its layers
// in place: the object's blocks in the order written, the declaration's two layers between
// them (the parser moves an object's own layers instead of copying them; the declared ones,
// shared, are copied and stay whole for the second object).
// expect: objects[0].material.pigment.color = [0,0,0.5,0,0.5]
// expect: len(objects[0].material.layers_below) = 4
// expect: objects[0].material.layers_below[0].pigment.color = [0,1,0,0,0.5]
// expect: objects[0].material.layers_below[1].pigment.color = [0,0,1,0,0.5]
// expect: objects[0].material.layers_below[2].pigment.color = [0.5,0,0,0,0.5]
// expect: objects[0].material.layers_below[3].pigment.color = [1,0,0,0,0.5]
// expect: objects[1].material.pigment.color = [0,1,0,0,0.5]
// expect: len(objects[1].material.layers_below) = 1
// expect: objects[1].material.layers_below[0].pigment.color = [0,0,1,0,0.5]
#version 3.7;
camera { location -5 * z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
#declare T = texture { pigment { rgbt <0, 0, 1, 0.5> } } texture { pigment { rgbt <0, 1, 0, 0.5> } }
sphere { 0, 1
  texture { pigment { rgbt <1, 0, 0, 0.5> } }
  texture { pigment { rgbt <0.5, 0, 0, 0.5> } }
  texture { T }
  texture { pigment { rgbt <0, 0, 0.5, 0.5> } }
}
sphere { 0, 1 texture { T } translate x }
