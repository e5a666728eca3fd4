// --skip-unsupported leaves out a light's area_light with its arguments, whether commas separate
// them or not (they are optional in POV-Ray), and its adaptive and jitter; the light stays.
// args: --skip-unsupported
// expect warning: area_light
// expect: len(lights) = 2
#version 3.7;
light_source { <0, 5, 0>, 1 area_light 2*x 2*z 3, 3 adaptive 1 jitter }
light_source { <0, 5, -5>, 1 area_light <2, 0, 0>, <0, 0, 2>, 4, 4 circular orient }
sphere { 0, 1 }
