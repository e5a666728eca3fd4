// Benchmark: the default scene (glass, chrome, spotlight, checker floor, CSG).
// -w640 -h480
#version 3.7;

#include "colors.inc"
#include "finish.inc"
#include "metals.inc"
#include "glass.inc"

global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera {
  location <0, 2.2, -6.5>
  look_at  <0, 0.9, 0>
  angle 48
}

light_source { <-6, 9, -7> color White * 0.9 }
light_source {
  <5, 7, -3> color rgb <1.0, 0.95, 0.85> * 0.6
  spotlight point_at <0, 0.8, 0> radius 18 falloff 30 tightness 5
}

background { color rgb <0.55, 0.7, 0.9> }

plane {
  y, 0
  pigment { checker color rgb 0.85 color rgb 0.15 scale 0.75 }
  finish { ambient 0.08 diffuse 0.75 reflection 0.08 }
}

// A glass ball: refraction through a sphere is the first thing pencils have to get right.
sphere {
  <0, 1, 0>, 1
  material {
    texture { pigment { color rgbf <0.97, 0.99, 0.98, 0.92> } finish { F_Glass4 } }
    interior { ior 1.5 }
  }
}

// A convex mirror and a matte ball either side of it.
sphere { <-2.2, 0.7, 0.6>, 0.7 texture { T_Chrome_3C } }
sphere {
  <2.1, 0.6, 0.4>, 0.6
  pigment { color rgb <0.8, 0.25, 0.2> }
  finish { phong 0.6 phong_size 60 }
}

// A row of small balls made by a loop and a macro, to show the scripting.
#macro Bead(P, C)
  sphere { P, 0.18 pigment { color C } finish { specular 0.4 roughness 0.02 } }
#end
#for (I, 0, 6)
  #local A = radians(I * 30 - 90);
  Bead(<3.2 * sin(A), 0.18, 2.6 + 1.2 * cos(A)>, rgb <0.2 + 0.1 * I, 0.5, 0.9 - 0.1 * I>)
#end

// CSG: a lens-shaped intersection of two spheres, tilted.
intersection {
  sphere { <0, 0, -0.6>, 1 }
  sphere { <0, 0, 0.6>, 1 }
  pigment { color rgb <0.3, 0.6, 0.35> }
  scale 0.5
  rotate <0, 30, 15>
  translate <-1.1, 0.5, -1.6>
}
