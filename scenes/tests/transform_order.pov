// Transform composition: later transforms apply after earlier ones.
// (4x4, row-major, p' = M p.)  The points printed by POV-Ray are the images
// of <1,0,0> under the same transforms, and match column 0 + column 3.
// expect debug-matches-povray
// expect debug: @@1.000000,1.000000,0.000000
// expect debug: @@0.000000,2.000000,0.000000
// rotate z*90 then translate x:
// expect: objects[0].transform = [[0,-1,0,1],[1,0,0,0],[0,0,1,0],[0,0,0,1]]
// translate x then rotate z*90:
// expect: objects[1].transform = [[0,-1,0,0],[1,0,0,1],[0,0,1,0],[0,0,0,1]]
// scale <2,3,4> then translate <1,2,3> then scale 2:
// expect: objects[2].transform = [[4,0,0,2],[0,6,0,4],[0,0,8,6],[0,0,0,1]]
#version 3.7;
#debug concat("@@", vstr(3, vrotate(x, z * 90) + x, ",", 0, 6), "\n")
#debug concat("@@", vstr(3, vrotate(x + x, z * 90), ",", 0, 6), "\n")
sphere { 0, 1 rotate z * 90 translate x }
sphere { 0, 1 translate x rotate z * 90 }
sphere { 0, 1 scale <2, 3, 4> translate <1, 2, 3> scale 2 }
