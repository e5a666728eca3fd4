// The camera inside objects (POV-Ray's InitRayContainerState): camera rays start inside
// every object that holds the camera. A solid (not hollow) "sky" plane above the camera
// keeps the fog off, and a hollow ball around the camera does not; rays leaving the clear
// ball are fogged only beyond it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 1, 0> angle 55 }
light_source { <3, 5, -3> color rgb 1 }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.3 } }
plane { y, 12 pigment { color rgb <0.3, 0.5, 1> } }
sphere { <0, 1.2, -5>, 1.5 pigment { color rgbt <1, 1, 1, 1> } hollow }
sphere { <0.8, 0.7, 0>, 0.7 pigment { color rgb <0.9, 0.4, 0.2> } }
fog { distance 6 color rgb <0.8, 0.2, 0.2> }
