// quartic and cubic (POV-Ray's Poly: the polynomial along the ray expanded term by term, solved
// by Solve_Polynomial's rules; normals from the gradient; inside where the value is below 1e-4):
// a torus written as a quartic (sturm), a piriform, a cubic saddle clipped to a box, and a
// sextic (poly 6: Sturm sequences only) above them.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.3, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, -1 pigment { checker color rgb 0.9, color rgb 0.4 } }
// (x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2), R = 1, r = 0.4
quartic { < 1, 0, 0, 0, 2, 0, 0, 2, 0, -2.32, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
            1, 0, 0, 2, 0, 1.68, 0, 0, 0, 0, 1, 0, -2.32, 0, 0.7056 >
          sturm pigment { color rgb <0.9, 0.5, 0.2> } finish { phong 0.5 } rotate 20*x translate <-1.8, 0.2, 0.5> }
quartic { < 4, 0, 0, -4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
            0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0 >
          pigment { color rgb <0.3, 0.8, 0.3> } rotate 90*z translate <0.2, -0.5, 0.3> }
// z = x^3 - 3 x y^2 (a monkey saddle), as x^3 - 3 x y^2 - z = 0
cubic { < 1, 0, 0, -3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0 >
        clipped_by { box { -0.8, 0.8 } } pigment { color rgb <0.3, 0.5, 0.9> } rotate -90*x translate <2, 0, 0.5> }
// (x^2 + y^2 + z^2)^3 - 0.9 xyz - 1 = 0: a ball dented along the diagonals
poly { 6, < 1, 0, 0, 0, 3, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3, 0, 0, 6, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -0.9, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 3, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, -1 >
       pigment { color rgb <0.8, 0.3, 0.6> } finish { phong 0.6 } scale 0.6 translate <0.3, 1.7, 1.5> }
