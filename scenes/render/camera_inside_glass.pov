// The camera inside a refracting, fading ball: its rays start inside it, so leaving it
// refracts with the ball's ior taken the right way round and the fade acts on the stretch
// from the camera to the ball's surface.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 0.3, -0.2> look_at <0, 0, 1> }
light_source { <0, 0, 0> color rgb 1 }
sphere { 0, 1 pigment { color rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 }
         interior { ior 1.5 fade_distance 1.5 fade_power 1 } }
plane { -z, -4 pigment { checker color rgb 1 color rgb 0 } finish { ambient 1 diffuse 0 } }
