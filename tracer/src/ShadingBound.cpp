#include "ShadingBound.h"

#include <algorithm>
#include <cmath>

namespace pencil::pencils {

double powerVariation(double c, double v, double s, double delta) {
    if (delta <= 0.0) return 0.0;
    if (c - delta <= 0.0) return std::max(v, std::pow(c + delta, s)); // the range reaches zero
    double x = delta / c;
    if (s < 1.0) return v * x; // concave: both sides within s x <= x (and 1 - (1-x)^s <= x)
    double y = s * x;
    double up = y <= 1.0 ? y + y * y : std::pow(1.0 + x, s) - 1.0;
    double down = std::min(1.0, y); // Bernoulli: (1 - x)^s >= 1 - s x
    return v * std::max(up, down);
}

namespace {
double spotFactor(const LightSource& light, double cosTheta) {
    if (!light.spotlight) return 1.0;
    if (cosTheta <= 0.0) return 0.0;
    double a = std::pow(cosTheta, light.tightness);
    double cosRadius = std::cos(light.radius * M_PI / 180.0), cosFalloff = std::cos(light.falloff * M_PI / 180.0);
    if (cosRadius > 0.0 && cosTheta < cosRadius) {
        if (cosTheta < cosFalloff) return 0.0;
        double p = (cosTheta - cosFalloff) / (cosRadius - cosFalloff);
        a *= (3 - 2 * p) * p * p;
    }
    return a;
}
double fadeFactor(const LightSource& light, double distance) {
    if (light.fadePower > 0.0 && std::abs(light.fadeDistance) > 1e-10)
        return 2.0 / (1.0 + std::pow(std::max(distance, 0.0) / light.fadeDistance, light.fadePower));
    return 1.0;
}
} // namespace

double attenuationVariation(const LightSource& light, double cosSpot, double distance, double dCos, double dDistance) {
    // Spot factor nondecreasing in the cosine, fade nonincreasing in the distance.
    double a = spotFactor(light, cosSpot) * fadeFactor(light, distance);
    double hi = spotFactor(light, std::min(cosSpot + dCos, 1.0)) * fadeFactor(light, std::max(distance - dDistance, 0.0));
    double lo = spotFactor(light, cosSpot - dCos) * fadeFactor(light, distance + dDistance);
    return std::max(hi - a, a - lo);
}

} // namespace pencil::pencils
