// A glass ball (ior 1.5, radius 1) focuses the camera's pencils onto a matte floor with a strong
// highlight placed at its back focal distance: refracted pencils reach the floor through and
// near their foci (system matrices nearly singular there), and sub-pencils whose shared
// shading cannot stay within the tolerance (the highlight, the caustic's spread) fall back to
// exact hits on the floor. The stress suite renders it and checks every pixel within its bound.
// -w96 -h72
camera { location <0, 0.4, -6> look_at <0, 0, 0> angle 30 }
light_source { <3, 6, -4> color rgb 1 shadowless }
light_source { <-4, 2, -6> color rgb 0.4 shadowless }
sphere { 0, 1 pigment { rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 } interior { ior 1.5 } }
plane { z, 1.5 pigment { rgb <0.9, 0.8, 0.6> } finish { diffuse 0.8 phong 0.8 phong_size 60 } }
sphere { <1.6, -0.2, 0.3>, 0.5 pigment { rgb <0.3, 0.6, 1> } finish { phong 1 phong_size 400 } }
