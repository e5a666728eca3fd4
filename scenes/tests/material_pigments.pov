// Solid and checker pigments, checker's default colours (blue, green), and
// pigment transforms.
// expect: objects[0].material.pigment.color = [1, 0, 0, 0, 0]
// expect: objects[1].material.pigment.color = [0.2, 0.4, 0.6, 0.5, 0.25]
// expect: objects[2].material.pigment.type = "checker"
// expect: objects[2].material.pigment.colors = [[1, 1, 1, 0, 0], [0, 0, 0, 0, 0]]
// expect: objects[3].material.pigment.colors = [[0, 0, 1, 0, 0], [0, 1, 0, 0, 0]]
// expect: objects[4].material.pigment.transform = [[0.5,0,0,0],[0,0.5,0,0],[0,0,0.5,0],[0,0,0,1]]
// expect: objects[5].material.pigment.color = [0, 0, 1, 0, 0]
#version 3.7;
sphere { 0, 1 pigment { color rgb <1, 0, 0> } }
sphere { 0, 1 pigment { rgbft <0.2, 0.4, 0.6, 0.5, 0.25> } }
sphere { 0, 1 pigment { checker color rgb 1, color rgb 0 } }
sphere { 0, 1 pigment { checker } }
sphere { 0, 1 pigment { checker rgb 1, rgb 0 scale 0.5 } }
#declare P = pigment { color blue 1 }
sphere { 0, 1 pigment { P } }
