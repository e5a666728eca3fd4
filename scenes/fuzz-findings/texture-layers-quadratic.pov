// 20000 texture blocks on one object took quadratic time (each new layer copied all those below:
// over 60 s; POV-Ray 0.8 s): found by an adversarial sweep.
#version 3.7;
camera { location -5 * z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
sphere { 0, 1 #for (I, 1, 20000) texture { pigment { rgbt <1, 0, 0, 0.99> } } #end }
