// interior_texture: the texture of a surface where a ray meets it from inside. Through a clear
// exterior the inside of the back wall shows; CSG children inherit it; shadow rays leaving the
// inside see it too.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.8, 0> angle 50 }
light_source { <-4, 7, -5> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.4 } }
sphere { <-1.4, 1, 0>, 1
         texture { pigment { color rgbf <1, 1, 1, 0.9> } }
         interior_texture { pigment { color rgb <0.9, 0.2, 0.1> } finish { phong 0.5 } } }
union {
  box { <0.6, 0, -0.6>, <1.4, 0.8, 0.2> }
  sphere { <2.2, 0.5, 0.5>, 0.5 }
  texture { pigment { color rgbf <0.6, 0.9, 0.6, 0.8> } }
  interior_texture { pigment { color rgb <0.2, 0.3, 0.9> } }
}
difference { sphere { <0.3, 0.6, -1.6>, 0.6 } box { <-0.5, 0.6, -2.5>, <1, 1.5, -0.8> }
             texture { pigment { color rgb <0.9, 0.8, 0.3> } }
             interior_texture { pigment { color rgb <0.3, 0.7, 0.8> } } }
