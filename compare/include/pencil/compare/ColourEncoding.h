#pragma once
// Transfer functions of image files, as POV-Ray 3.7 writes them (float precision matters for
// pixel-exact agreement: POV-Ray encodes in float).

namespace pencil {

// sRGB encoding of a linear value in [0,1]: 12.92x below 0.0031308, else 1.055 x^(1/2.4) - 0.055.
float srgbEncode(float linear);
float srgbDecode(float encoded);
// POV-Ray's quantisation: floor(clip(v, 0, 1) * max + 0.5).
unsigned quantise(float v, unsigned maxValue);

} // namespace pencil
