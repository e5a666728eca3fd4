// Benchmark: CSG (intersections, differences, merges) of transparent and mirrored quadrics.
// (Nothing rests exactly on the floor: coincident surfaces give arbitrary results in any tracer.)
// -w640 -h480
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 3, -9> look_at <0, 1, 0> angle 45 }
light_source { <-6, 10, -8> color rgb 1 }
background { color rgb <0.6, 0.7, 0.85> }
plane { y, 0 pigment { checker color rgb 1, color rgb 0.2 } finish { reflection 0.05 } }
#for (I, 0, 5)
  intersection {
    sphere { <0, 0, -0.7>, 1 }
    sphere { <0, 0, 0.7>, 1 }
    pigment { color rgbf <0.9, 0.95, 1, 0.9> }
    finish { phong 0.8 reflection { 0.05, 0.5 fresnel } conserve_energy }
    interior { ior 1.5 }
    rotate <0, I * 30, 20> translate <-4 + I * 1.6, 1, 0>
  }
#end
difference {
  box { <-1, 0.01, -1>, <1, 2, 1> }
  cylinder { <0, 1, -2>, <0, 1, 2>, 0.6 }
  sphere { <0, 2, 0>, 0.8 }
  pigment { color rgb <0.8, 0.6, 0.2> } finish { metallic reflection 0.4 specular 0.5 roughness 0.02 }
  translate <0, 0, 3>
}
merge {
  cylinder { <-3, 0.01, 3>, <-3, 2, 3>, 0.5 }
  sphere { <-3, 2, 3>, 0.7 }
  pigment { color rgbt <0.3, 1, 0.4, 0.7> } interior { ior 1.33 fade_distance 1 fade_power 2 fade_color rgb <0.2, 0.8, 0.3> }
}
