#include "pencil/compare/ColourEncoding.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pencil {

float srgbEncode(float x) {
    if (x <= 0.0031308f) return 12.92f * x;
    return 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float srgbDecode(float v) {
    if (v <= 0.04045f) return v / 12.92f;
    return std::pow((v + 0.055f) / 1.055f, 2.4f);
}


SrgbQuantiser::SrgbQuantiser(unsigned maxValue) : maxValue_(maxValue), least_(maxValue + 1, 0.0f) {
    auto level = [&](float v) { return quantise(srgbEncode(v), maxValue); };
    for (unsigned k = 1; k <= maxValue; ++k) {
        // The exact inverse of the encoding at the level's lower edge, then ulp steps to the
        // float where the level is first reached (a few at most: both are rounded once).
        double edge = (static_cast<double>(k) - 0.5) / maxValue;
        double guess = edge <= 0.04045 ? edge / 12.92 : std::pow((edge + 0.055) / 1.055, 2.4);
        float v = std::max(static_cast<float>(guess), least_[k - 1]);
        while (level(v) < k) v = std::nextafter(v, 2.0f);
        while (v > least_[k - 1] && level(std::nextafter(v, -1.0f)) >= k) v = std::nextafter(v, -1.0f);
        least_[k] = v;
    }
}

const SrgbQuantiser& SrgbQuantiser::forMax(unsigned maxValue) {
    // Built on first use (thread-safe statics); the 16-bit table takes a few milliseconds.
    if (maxValue == 255) {
        static const SrgbQuantiser eight(255);
        return eight;
    }
    if (maxValue == 65535) {
        static const SrgbQuantiser sixteen(65535);
        return sixteen;
    }
    throw std::invalid_argument("SrgbQuantiser: 255 or 65535 levels only");
}

} // namespace pencil
