// Shadows through glass that pencil mode knows without shadow rays: a glass ball and a lens
// seen from inside (each shadow ray leaves them once), the floor beyond the ball in its shadow
// (each shadow ray crosses it twice) and an opaque ball's umbra, under a point light and a
// spotlight; the pixels must match exact tracing and POV-Ray all the same.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 2.4, -6> look_at <0, 0.8, 0.5> angle 50 }
light_source { <-3, 8, -5> color rgb 0.9 }
light_source { <4, 6, -2> color rgb <1, 0.9, 0.8> * 0.6 spotlight point_at <0, 0.8, 0> radius 20 falloff 30 }
background { color rgb <0.5, 0.65, 0.85> }
plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.2 scale 0.5 } finish { diffuse 0.8 } }
sphere { <-0.4, 1.1, 0.4>, 1 pigment { color rgbf <0.9, 0.95, 1, 0.85> } finish { phong 0.6 reflection 0.05 }
         interior { ior 1.5 } }
intersection {
  sphere { <0, 0, -0.6>, 1 } sphere { <0, 0, 0.6>, 1 }
  pigment { color rgbf <1, 0.9, 0.7, 0.8> } finish { phong 0.5 } interior { ior 1.4 }
  scale 0.7 rotate <0, 40, 15> translate <1.7, 0.9, -0.6>
}
sphere { <-2.2, 0.5, 1.5>, 0.5 pigment { color rgb <0.3, 0.5, 0.8> } finish { phong 0.3 } }
