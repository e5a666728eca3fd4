// layered textures: two and three texture blocks on one object (the last written on top), a
// filtering and a transmitting top layer over patterned bases, a declared layered texture
// modified and moved where it is used, an object pigment replacing the top layer, shadows
// through layers (every layer filters the light).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-5, 9, -7> color rgb 1 }
light_source { <4, 6, -6> color rgb 0.4 }
plane { y, 0
  texture { pigment { checker color rgb 0.8 color rgb 0.2 } }
  texture { pigment { gradient x color_map { [0 rgbt <1, 0, 0, 0.3>] [0.5 rgbt <1, 1, 1, 1>] [1 rgbt <0, 0, 1, 0.5>] } scale 3 } finish { diffuse 0.7 } }
}
sphere { <-2.2, 0.8, 0>, 0.8
  texture { pigment { color rgb <0.2, 0.6, 1> } finish { phong 0.5 } }
  texture { pigment { bozo color_map { [0 rgbt <1, 1, 1, 1>] [0.6 rgbt <1, 1, 1, 1>] [0.8 rgbf <1, 0.8, 0.2, 0.5>] [1 rgb <1, 0.4, 0>] } scale 0.3 } finish { ambient 0.2 specular 0.4 } }
}
sphere { <0, 0.8, 0>, 0.8
  texture { pigment { checker color rgb <0.9, 0.1, 0.1> color rgb <0.9, 0.9, 0.2> scale 0.4 } }
  texture { pigment { gradient y color_map { [0 rgbf <0.3, 1, 0.3, 0.8>] [1 rgbt <0, 0, 0, 1>] } scale 1.6 translate -0.8*y } finish { diffuse 0.4 } }
  texture { pigment { wood color_map { [0 rgbt <1, 1, 1, 1>] [0.85 rgbt <1, 1, 1, 1>] [1 rgb <0.2, 0.1, 0.5>] } scale 0.1 rotate x*90 } finish { phong 0.8 phong_size 60 } }
}
#declare T_Two = texture { pigment { color rgb <0.1, 0.5, 0.2> } finish { emission 0.1 } } texture { pigment { granite color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbt <1, 1, 1, 1>] [1 rgbf <1, 1, 1, 0.7>] } scale 0.6 } }
sphere { <2.2, 0.8, 0>, 0.8 texture { T_Two translate <0.2, 0.1, 0> } rotate y*20 }
box { <-1.6, 0, -2.4>, <-0.6, 0.5, -1.6> texture { T_Two } pigment { color rgbt <1, 0.9, 0.6, 0.6> } }
box { <0.6, 0, -2.4>, <1.6, 0.5, -1.6> texture { pigment { color rgb <0.6, 0.2, 0.6> } } texture { pigment { color rgbf <1, 1, 1, 0.9> } finish { diffuse 0.3 } } }
sphere { <0, 2.6, 1.5>, 0.5 texture { pigment { color rgb 1 } } texture { pigment { color rgbf <0.2, 0.4, 1, 0.7> } } texture { pigment { color rgbt <1, 0.5, 0, 0.4> } } }
