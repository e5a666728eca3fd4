#include "pencil/compare/ColourEncoding.h"

#include <algorithm>
#include <cmath>

namespace pencil {

float srgbEncode(float x) {
    if (x <= 0.0031308f) return 12.92f * x;
    return 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float srgbDecode(float v) {
    if (v <= 0.04045f) return v / 12.92f;
    return std::pow((v + 0.055f) / 1.055f, 2.4f);
}

unsigned quantise(float v, unsigned maxValue) {
    float c = std::clamp(v, 0.0f, 1.0f);
    return static_cast<unsigned>(std::floor(c * static_cast<float>(maxValue) + 0.5f));
}

} // namespace pencil
