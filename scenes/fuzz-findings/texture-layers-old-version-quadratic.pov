// Texture blocks layered on one object in a version 3.1 (or older) scene took quadratic time:
// each layer noted that layering is unsupported there, and every note so far was moved behind
// the new layer's (20000 layers: 1.6 s, 12 s under the fuzzer's sanitizers; 120000: about a
// minute). Found by the fuzzer from texture-layers-quadratic.pov. The notes now keep source
// order by appending the top's; this ends at once with the located error (status 2).
#version 2.7;
camera { location -5 * z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
sphere { 0, 1 #for (I, 1, 120000) texture { pigment { rgbt <1, 0, 0, 0.99> } } #end }
