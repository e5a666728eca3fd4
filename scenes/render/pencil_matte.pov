// Smooth matte and glossy surfaces under every kind of light: the paraxial hits and their
// shading bound carry most pixels here (point, spot, parallel and fading lights, brilliance,
// phong, specular and metallic finishes, a scaled and rotated ellipsoid, a checker floor).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 0.8 }
light_source { <4, 5, -2> color rgb <1, 0.9, 0.7> spotlight point_at <0, 0, 0> radius 20 falloff 35 tightness 4 }
light_source { <0, 10, 0> color rgb 0.25 parallel point_at <0, 0, 0> }
light_source { <2, 2, -4> color rgb 0.5 fade_distance 3 fade_power 2 }
plane { y, 0 pigment { checker color rgb 0.8, color rgb 0.4 scale 1.5 } finish { diffuse 0.7 } }
sphere { <-1.6, 0.7, 0.3>, 0.7 pigment { color rgb <0.8, 0.3, 0.2> } finish { phong 0.7 phong_size 30 } }
sphere { 0, 1 scale <0.9, 0.5, 0.6> rotate <0, 30, 15> translate <0.3, 0.6, 0.8>
         pigment { color rgb <0.3, 0.7, 0.4> } finish { specular 0.6 roughness 0.02 brilliance 2 } }
sphere { <1.8, 0.6, -0.2>, 0.6 pigment { color rgb <0.9, 0.8, 0.3> } finish { metallic 0.8 phong 0.9 phong_size 80 } }
