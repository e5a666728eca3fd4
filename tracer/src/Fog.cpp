#include "Fog.h"

#include "Noise.h"

#include <algorithm>
#include <cmath>

namespace pencil::exact {

namespace {

// Interiors of objects that are not hollow (a CSG child is hollow when it or a parent is).
void collectSolid(const Object& o, bool hollowAbove, std::vector<const Interior*>& out) {
    const bool hollow = hollowAbove || o.hollow;
    if (o.children.empty()) {
        if (!hollow && o.interior && std::find(out.begin(), out.end(), o.interior.get()) == out.end())
            out.push_back(o.interior.get());
        return;
    }
    for (const auto& c : o.children) collectSolid(*c, hollow, out);
}

// The ground fog's mean density along a path whose heights (in fog_alt units above
// fog_offset) run from `start` to `end`: 1 below 0, 1 / (1 + h^2) above.
double groundDensity(double start, double end) {
    if (start <= 0.0) return end <= 0.0 ? 1.0 : (std::atan(end) - start) / (end - start);
    if (end <= 0.0) return (std::atan(start) - end) / (start - end);
    double delta = start - end;
    return std::abs(delta) > kEpsilon ? (std::atan(start) - std::atan(end)) / delta : 1.0 / (start * start + 1.0);
}

} // namespace

SceneFog::SceneFog(const Scene& scene) : noiseGenerator_(scene.settings.noiseGenerator) {
    const auto& fogs = scene.settings.fogs;
    // POV-Ray links each new fog in front of the list: the last one is applied first.
    for (auto it = fogs.rbegin(); it != fogs.rend(); ++it) {
        if (!(std::abs(it->distance) > kEpsilon)) continue; // fogs with no distance do nothing
        const Colour& c = it->colour;
        fogs_.push_back(One{&*it, Rgb((1.0 - c.filter) + c.filter * c.rgb().array())});
        if (it->turbulence || (it->type == 2 && !(it->alt > 0.0))) boundable_ = false;
    }
    if (!fogs_.empty())
        for (const auto& o : scene.objects) collectSolid(*o, false, solid_);
}

bool SceneFog::fogsInside(const Interior* const* interiors, int count) const {
    for (int i = 0; i < count; ++i)
        if (std::find(solid_.begin(), solid_.end(), interiors[i]) != solid_.end()) return false;
    return true;
}

double SceneFog::attenuation(const One& one, const Ray& ray, double width) const {
    const Fog& fog = *one.fog;
    double density = 1.0;
    Vec3 p;
    if (fog.type == 2) {
        const Vec3 p1 = ray.origin, p2 = p1 + ray.direction * width;
        double start = (p1.dot(fog.up) - fog.offset) / fog.alt, end = (p2.dot(fog.up) - fog.offset) / fog.alt;
        density = groundDensity(start, end);
        p = (p1 + p2) * 0.5;
    } else if (fog.turbulence) {
        p = ray.origin + ray.direction * (width / 2.0);
    }
    if (fog.turbulence) {
        // The farther, the less the turbulence counts.
        p = p.cwiseProduct(fog.turbulence->amount);
        double k = std::exp(-width / fog.distance);
        width *= 1.0 - k * std::min(1.0, patterns::turbulence(p, *fog.turbulence, noiseGenerator_) * fog.turbDepth);
    }
    double a = std::exp(-width * density / fog.distance);
    return std::max(a, fog.colour.transmit); // the fog's transmit is the least it lets through
}

FogTerms SceneFog::terms(const Ray& ray, double depth) const {
    FogTerms t;
    for (const One& f : fogs_) {
        double a = attenuation(f, ray, depth);
        t.attenuation *= a * f.weight;
        t.colour += (1.0 - a) * f.fog->colour.rgb();
    }
    return t;
}

Rgb SceneFog::bound(const Ray& ray, double depth, double depthError, const Rgb& colour, const Rgb& error) const {
    // Each a_i is monotone in the depth (its optical depth grows with it), so over the depth's
    // interval it lies between its values at the ends; those are widened by the rounding of
    // the exponent (the ground fog's two formulas for a near-level ray differ by < 1e-10 in
    // density). The product and the sum are then bounded term by term.
    const double lo = std::max(depth - depthError, 0.0), hi = depth + depthError;
    Rgb attLo = Rgb::Ones(), attHi = Rgb::Ones(), sumLo = Rgb::Zero(), sumHi = Rgb::Zero();
    const FogTerms nominal = terms(ray, depth);
    for (const One& f : fogs_) {
        const Fog& fog = *f.fog;
        double a0 = attenuation(f, ray, lo), a1 = attenuation(f, ray, hi), a = attenuation(f, ray, depth);
        double slack = 1e-9 * (hi + 1.0) / std::abs(fog.distance) + 1e-12;
        double aMin = std::min({a0, a1, a}) * std::exp(-slack) - 1e-15;
        double aMax = std::max({a0, a1, a}) * std::exp(slack) + 1e-15;
        for (int k = 0; k < 3; ++k) {
            // [aMin, aMax] * weight, then times the running product (both intervals).
            double w = f.weight[k], x0 = aMin * w, x1 = aMax * w;
            double p[4] = {attLo[k] * x0, attLo[k] * x1, attHi[k] * x0, attHi[k] * x1};
            attLo[k] = *std::min_element(p, p + 4);
            attHi[k] = *std::max_element(p, p + 4);
            double c = fog.colour.rgb()[k], s0 = (1.0 - aMin) * c, s1 = (1.0 - aMax) * c;
            sumLo[k] += std::min(s0, s1);
            sumHi[k] += std::max(s0, s1);
        }
    }
    Rgb out;
    for (int k = 0; k < 3; ++k) {
        double dA = std::max(attHi[k] - nominal.attenuation[k], nominal.attenuation[k] - attLo[k]);
        double dS = std::max(sumHi[k] - nominal.colour[k], nominal.colour[k] - sumLo[k]);
        double v = dS + dA * (std::abs(colour[k]) + error[k]) + std::abs(nominal.attenuation[k]) * error[k];
        out[k] = v * (1.0 + 1e-12) + 1e-15 * (std::abs(nominal.apply(colour)[k]) + 1.0);
    }
    return out;
}

} // namespace pencil::exact
