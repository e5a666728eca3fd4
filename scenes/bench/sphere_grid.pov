// Benchmark: 900 spheres over a plane, lit by two lights (the BVH and shadow rays at work).
// -w640 -h480
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 14, -22> look_at <0, 0, 2> angle 50 }
light_source { <-20, 30, -20> color rgb 0.8 }
light_source { <25, 20, -10> color rgb <0.4, 0.45, 0.5> }
background { color rgb <0.2, 0.25, 0.35> }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.5 scale 2 } finish { diffuse 0.8 } }
#declare R = seed(7);
#for (I, -15, 14)
  #for (J, -15, 14)
    sphere { <I * 1.2 + 0.6, 0.45, J * 1.2 + 0.6>, 0.45
      pigment { color rgb <rand(R), rand(R), rand(R)> }
      finish { phong 0.5 phong_size 40 reflection 0.1 } }
  #end
#end
