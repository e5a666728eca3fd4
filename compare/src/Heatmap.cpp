#include "pencil/compare/Heatmap.h"

#include "pencil/compare/ColourEncoding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace pencil {

namespace {

// The display colour (sRGB-encoded) for a ratio |diff| / allowance.
std::array<float, 3> rampColour(double ratio) {
    if (ratio == 0.0) return {0.0f, 0.0f, 0.0f};
    if (ratio <= 1.0) {
        float t = static_cast<float>(ratio);
        return {t, 0.35f + 0.65f * t, 0.0f};
    }
    double beyond = std::isfinite(ratio) ? std::min(1.0, std::log10(ratio) / 2.0) : 1.0;
    return {static_cast<float>(0.55 + 0.45 * beyond), 0.0f, 0.0f};
}

} // namespace

LinearImage differenceHeatmap(const LinearImage& ours, const LinearImage& ref, const ComparisonOptions& options) {
    // compareImages checks sizes and consistency; the heatmap needs the same guarantees.
    if (ours.width != ref.width || ours.height != ref.height)
        throw ImageError("size mismatch: ours is " + std::to_string(ours.width) + "x" + std::to_string(ours.height) +
                         ", the reference " + std::to_string(ref.width) + "x" + std::to_string(ref.height));
    std::size_t n = std::size_t(3) * std::max(ours.width, 0) * std::max(ours.height, 0);
    if (ours.rgb.size() != n || ref.rgb.size() != n || (!ours.error.empty() && ours.error.size() != n))
        throw ImageError("the images' pixel data does not match their size");
    LinearImage map;
    map.width = ours.width;
    map.height = ours.height;
    map.rgb.resize(n);
    for (std::size_t i = 0; i < n; i += 3) {
        double ratio = 0.0;
        for (std::size_t c = 0; c < 3; ++c) {
            double d = std::abs(double(ours.rgb[i + c]) - double(ref.rgb[i + c]));
            double allowance = channelAllowance(ours, ref, i + c, options);
            double r = d == 0.0 ? 0.0 : allowance > 0.0 ? d / allowance : std::numeric_limits<double>::infinity();
            if (std::isnan(r)) r = std::numeric_limits<double>::infinity();
            ratio = std::max(ratio, r);
        }
        auto colour = rampColour(ratio);
        for (std::size_t c = 0; c < 3; ++c) map.rgb[i + c] = srgbDecode(colour[c]);
    }
    return map;
}

} // namespace pencil
