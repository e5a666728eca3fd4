// fog: two constant fogs (fog_type 1) over a receding checker floor: a plain grey one and a
// filtering, partly transmitting coloured one (its transmit is the least it lets through);
// rays that meet nothing are fogged over POV-Ray's largest depth.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 1, 4> angle 60 }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.1, 0.2, 0.5> }
fog { distance 14 color rgb <0.7, 0.7, 0.75> }
fog { fog_type 1 distance 40 color rgbft <1, 0.6, 0.3, 0.6, 0.15> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } }
sphere { <0, 1, 3>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
sphere { <-2.5, 0.8, 9>, 0.8 pigment { rgb <0.2, 0.8, 0.3> } }
sphere { <3, 2, 20>, 2 pigment { rgb 0.8 } }
