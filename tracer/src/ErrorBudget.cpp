#include "ErrorBudget.h"

#include <algorithm>
#include <cmath>

namespace pencil::pencils {

namespace {
// IEC 61966-2-1, as the PNG writer encodes.
double srgbEncode(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}
double srgbSlope(double x) { return x <= 0.0031308 ? 12.92 : 1.055 / 2.4 * std::pow(x, 1.0 / 2.4 - 1.0); }
double srgbDecode(double v) {
    v = std::clamp(v, 0.0, 1.0);
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}
} // namespace

ErrorBudget::ErrorBudget(double tolerance, double gamma, bool legacy)
    : tolerance_(tolerance), gamma_(gamma), legacy_(legacy), identity_(!legacy && std::abs(gamma - 1.0) < 1e-12) {
    for (std::size_t i = 0; i < slope_.size(); ++i) slope_[i] = srgbSlope(static_cast<double>(i) / 1024.0);
}

double ErrorBudget::toLinear(double v) const {
    if (legacy_) return srgbDecode(v);
    return v > 0.0 ? std::pow(v, gamma_) : v;
}

double ErrorBudget::steps(double v, double e) const {
    if (!(e >= 0.0) || !std::isfinite(v)) return INFINITY;
    if (identity_) {
        double lo = std::max(v - e, 0.0);
        if (lo >= 1.0) return 0.0; // clipped to white either way
        double slope = slope_[static_cast<std::size_t>(std::clamp(lo, 0.0, 1.0) * 1024.0)];
        return 255.0 * std::max(slope, 1.0) * e;
    }
    double x = toLinear(v), hi = toLinear(v + e), lo = toLinear(std::max(v - e, 0.0));
    auto clip = [](double t) { return std::clamp(t, 0.0, 1.0); };
    double encoded = std::max(srgbEncode(hi) - srgbEncode(x), srgbEncode(x) - srgbEncode(lo));
    double linear = std::max(clip(hi) - clip(x), clip(x) - clip(lo));
    return 255.0 * std::max(encoded, linear);
}

} // namespace pencil::pencils
