// POV-Ray's rotate <a,b,c> rotates about x, then y, then z (left-handed).
// Columns of the matrix are the images of x, y and z; POV-Ray's vrotate
// gives the same images.
// expect debug-matches-povray
// expect debug: @@0.000000,0.000000,1.000000
// expect: objects[0].transform = [[1,0,0,0],[0,0,-1,0],[0,1,0,0],[0,0,0,1]]
// expect: objects[1].transform = [[0,0,1,0],[0,1,0,0],[-1,0,0,0],[0,0,0,1]]
// rotate <90, 90, 0>: x -> -z, y -> x, z -> -y
// expect: objects[2].transform = [[0,1,0,0],[0,0,-1,0],[-1,0,0,0],[0,0,0,1]]
#version 3.7;
#macro V3(V) #debug concat("@@", vstr(3, V, ",", 0, 6), "\n") #end
V3(vrotate(y, x * 90))
V3(vrotate(x, y * 90))
V3(vrotate(x, <90, 90, 0>)) V3(vrotate(y, <90, 90, 0>)) V3(vrotate(z, <90, 90, 0>))
sphere { 0, 1 rotate x * 90 }
sphere { 0, 1 rotate y * 90 }
sphere { 0, 1 rotate <90, 90, 0> }
