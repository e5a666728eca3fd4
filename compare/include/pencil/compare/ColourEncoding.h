#pragma once
// Transfer functions of image files, as POV-Ray 3.7 writes them (float precision matters for
// pixel-exact agreement: POV-Ray encodes in float).

#include <algorithm>
#include <vector>

namespace pencil {

// sRGB encoding of a linear value in [0,1]: 12.92x below 0.0031308, else 1.055 x^(1/2.4) - 0.055.
float srgbEncode(float linear);
float srgbDecode(float encoded);
// POV-Ray's quantisation: floor(clip(v, 0, 1) * max + 0.5) (inline: it runs per sample).
inline unsigned quantise(float v, unsigned maxValue) {
    const float c = std::clamp(v, 0.0f, 1.0f);
    // floor of a value >= 0.5 is its truncation (a conversion, where std::floor was a call).
    return static_cast<unsigned>(c * static_cast<float>(maxValue) + 0.5f);
}

// quantise(srgbEncode(v), maxValue) for maxValue 255 or 65535, the same for every float, at a
// fraction of the cost (the power per sample was most of a PNG's writing time). The composite
// never decreases with v (checked over every float in [0, 1] at both depths), so its value is
// the number of levels whose least input is at or below v: a search of a table of those
// least inputs, built once per depth from the encoding itself. NaN gives 0.
class SrgbQuantiser {
public:
    static const SrgbQuantiser& forMax(unsigned maxValue);
    unsigned operator()(float v) const {
        if (!(v > 0.0f)) return 0;
        unsigned k = 0; // the largest k with least_[k] <= v; least_[0] = 0 and 0 < v
        for (unsigned step = (maxValue_ + 1) / 2; step; step >>= 1)
            if (least_[k + step] <= v) k += step;
        return k;
    }

private:
    explicit SrgbQuantiser(unsigned maxValue);
    unsigned maxValue_;
    std::vector<float> least_; // least_[k]: the least float with quantise(srgbEncode(.)) >= k
};

} // namespace pencil
