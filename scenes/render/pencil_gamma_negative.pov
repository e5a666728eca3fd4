// assumed_gamma 2.2 over a floor whose colour crosses zero (a light of negative colour): the
// error bound is mapped to linear light with the value, and its lower side must reach below
// zero (pencil mode's model-lit floor had lost it, and with it the bound).
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { location <0, 3, -4> look_at <0, 0, 0> angle 70 }
light_source { <-2, 3, -1> color rgb 3 }
light_source { <1, 1.2, 0> color rgb -6 }
background { color rgb 0.2 }
plane { y, 0 pigment { color rgb 1 } finish { ambient 0 diffuse 1 } }
