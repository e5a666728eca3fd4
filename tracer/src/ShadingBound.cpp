#include "ShadingBound.h"

#include "ExactTracer.h"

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

bool monotoneTerms(const LightSource& light, const Finish& finish) {
    if (light.spotlight && light.tightness < 0.0) return false;
    if (light.fadePower > 0.0 && std::abs(light.fadeDistance) > exact::kEpsilon && light.fadeDistance < 0.0) return false;
    if (finish.diffuse != 0.0 && finish.brilliance < 0.0) return false;
    if (finish.phong != 0.0 && finish.phongSize < 0.0) return false;
    if (finish.specular != 0.0 && !(finish.roughness > 0.0)) return false;
    return true;
}

double attenuationVariation(const LightSource& light, double cosSpot, double distance, double dCos, double dDistance) {
    // The spot factor grows with the cosine, the fade falls with the distance.
    double a = exact::lightAttenuation(light, cosSpot, distance);
    double hi = exact::lightAttenuation(light, std::min(cosSpot + dCos, 1.0), std::max(distance - dDistance, 0.0));
    double lo = exact::lightAttenuation(light, cosSpot - dCos, distance + dDistance);
    return std::max(hi - a, a - lo);
}

} // namespace pencil::pencils
