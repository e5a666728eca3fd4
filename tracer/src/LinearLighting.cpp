#include "LinearLighting.h"

#include "ExactTracer.h"

#include <algorithm>
#include <cmath>

namespace pencil::pencils {

namespace {

// Gates in the shading compare computed values with epsilon; a gate counts as decided only
// with this much room, so that rounding cannot switch it for a point of the ball.
constexpr double kGateMargin = 1e-9;

// The spotlight factor A = c^t s(c) (lightAttenuation without fade) on a cosine interval
// [lo, hi] with 0 < lo: its value range and bounds of |A'| and |A''| there, and A'(c0).
struct SpotTerms {
    double min = 1, max = 1, slope = 0, d1 = 0, d2 = 0;
};

bool spotTerms(const LightSource& light, double c0, double lo, double hi, SpotTerms& out) {
    const double t = light.tightness;
    const exact::SpotCosines cone = exact::spotCosines(light);
    const double cr = cone.radius, cf = cone.falloff;
    const bool spline = cr > 0.0; // lightAttenuation applies the spline only then
    const double w = cr - cf;
    // The spline s on [cf, cr) as lightAttenuation applies it: s = (3 - 2u) u^2, u = (c - cf) / w;
    // 1 from cr on, 0 below cf.
    auto s = [&](double c) { return !spline || c >= cr ? 1.0 : exact::cubicSpline(cf, cr, c); };
    double s1 = 0, s2 = 0; // bounds of |s'| = 6 u (1 - u) / w and |s''| = |6 - 12 u| / w^2 on the interval
    if (spline && lo < cr) {
        if (!(w > 0.0)) return false; // a step where falloff is inside radius: no derivative
        if (hi > cf) {
            const double uLo = std::clamp((lo - cf) / w, 0.0, 1.0), uHi = std::clamp((hi - cf) / w, 0.0, 1.0);
            const double uMid = std::clamp(0.5, uLo, uHi); // s' is largest nearest u = 1/2
            s1 = 6.0 * uMid * (1.0 - uMid) / w * (1.0 + 1e-12);
            s2 = std::max(std::abs(6.0 - 12.0 * uLo), std::abs(6.0 - 12.0 * uHi)) / (w * w) * (1.0 + 1e-12);
        }
    }
    // sup of c^e over [lo, hi] (c > 0): at hi for e >= 0, else at lo.
    auto sup = [&](double e) { return e >= 0.0 ? std::pow(hi, e) : std::pow(lo, e); };
    const double sMax = s(hi); // s grows with c
    out.max = std::pow(hi, t) * sMax;
    out.min = std::pow(lo, t) * s(lo);
    out.d1 = (t > 0.0 ? t * sup(t - 1.0) * sMax : 0.0) + sup(t) * s1;
    out.d2 = (t > 0.0 ? t * std::abs(t - 1.0) * sup(t - 2.0) * sMax + 2.0 * t * sup(t - 1.0) * s1 : 0.0) + sup(t) * s2;
    double ds0 = 0.0; // s'(c0)
    if (spline && c0 >= cf && c0 < cr) {
        double u = (c0 - cf) / w;
        ds0 = 6.0 * u * (1.0 - u) / w;
    }
    out.slope = (t > 0.0 ? t * std::pow(c0, t - 1.0) * s(c0) : 0.0) + std::pow(c0, t) * ds0;
    return true;
}

} // namespace

bool LinearLighting::build(const std::vector<LightSource>& lights, std::uint64_t culled, const Vec3& p0,
                           const Vec3& n, double radius) {
    p0_ = p0;
    e0_ = Rgb::Zero();
    jacobian_.setZero();
    halfHessian_ = Rgb::Zero();
    for (std::size_t li = 0; li < lights.size(); ++li) {
        if (li < 64 && (culled >> li & 1u)) continue;
        const LightSource& light = lights[li];
        if (light.fadePower > 0.0 && std::abs(light.fadeDistance) > exact::kEpsilon) return false; // no bound here
        if (light.spotlight && light.tightness < 0.0) return false; // c^t falls with c: spotTerms' bounds assume it grows
        const double colourMax = light.colour.abs().maxCoeff();
        const Vec3 spotDir = light.spotlight || light.parallel ? Vec3((light.pointAt - light.position).normalized())
                                                               : Vec3::Zero();
        // The colour gate of lightContribution (every channel of colour * A under epsilon:
        // nothing), decided for the whole range [aMin, aMax] of A, or no model.
        auto gate = [&](double aMin, double aMax, bool& off) {
            off = aMax * colourMax < exact::kEpsilon * (1.0 - kGateMargin);
            return off || aMin * colourMax > exact::kEpsilon * (1.0 + kGateMargin);
        };
        if (light.parallel) {
            // The same direction, cosine and attenuation at every point: a constant term,
            // computed as lightContribution computes it.
            const Vec3 toLight = -spotDir;
            const double a = exact::lightAttenuation(light, light.spotlight ? -toLight.dot(spotDir) : 1.0, 0.0);
            const double g = n.dot(toLight);
            bool off = false;
            if (!gate(a, a, off)) return false;
            if (off || g < exact::kEpsilon) continue;
            e0_ += light.colour * (a * g);
            continue;
        }
        const Vec3 v = light.position - p0;
        const double d0 = v.norm();
        if (!(radius < 0.5 * d0)) return false;
        const double dMin = d0 - radius;
        const Vec3 L = v / d0;
        const double reach = radius / dMin; // how far a cosine with |grad| <= 1/d moves in the ball
        // g = N.L: grad g = -(N - g L) / d. On the plane g = h / d with h = N.(X - P) fixed,
        // so there |grad g| <= |h| / d^2 and |Hess g| <= 2 |h| / d^3 (Hess 1/d has the
        // eigenvalues 2/d^3 and -1/d^3).
        const double g0 = n.dot(L);
        const double h = std::abs(n.dot(v));
        const double gLo = g0 - reach, gHi = g0 + reach;
        if (gHi < exact::kEpsilon * (1.0 - kGateMargin)) continue; // behind the patch everywhere
        if (!(gLo > exact::kEpsilon * (1.0 + kGateMargin))) return false;
        const Vec3 gradG = -(n - g0 * L) / d0;
        double a0 = 1.0;
        Vec3 gradA = Vec3::Zero();
        SpotTerms spot;
        double gradC = 0.0; // |grad c| <= sin(angle from the spot axis) / d over the ball
        if (light.spotlight) {
            // c = -S.L: grad c = (S + c L) / d.
            const double c0 = -L.dot(spotDir);
            const double cLo = c0 - reach, cHi = std::min(1.0, c0 + reach);
            if (cHi <= 0.0) continue; // lightAttenuation is zero for c <= 0: nothing anywhere
            if (!(cLo > 0.0)) return false;
            gradC = std::sqrt(std::max(0.0, 1.0 - cLo * cLo)) / dMin * (1.0 + 1e-12);
            if (!spotTerms(light, c0, cLo, cHi, spot)) return false;
            a0 = exact::lightAttenuation(light, c0, d0);
            gradA = spot.slope * (spotDir + c0 * L) / d0;
        }
        bool off = false;
        if (!gate(spot.min, spot.max, off)) return false;
        if (off) continue;
        const double s0 = a0 * g0;
        const Vec3 gradS = a0 * gradG + g0 * gradA;
        // Hessian of s = A g over the ball: A |Hess g| + |g| |Hess A| + 2 |grad A| |grad g|,
        // with grad A = A'(c) grad c, Hess A = A'' grad c grad c^T + A' Hess c, |grad c| =
        // |S - c w| / d = sin / d and |Hess c| <= 3/d^2 (a unit vector field's derivatives).
        const double inv = 1.0 / dMin, inv2 = inv * inv;
        const double gMax = std::min(1.0, h * inv);
        const double hessGMax = 2.0 * h * inv2 * inv, gradGMax = h * inv2;
        const double hessA = spot.d2 * gradC * gradC + spot.d1 * 3.0 * inv2;
        const double hessS = spot.max * hessGMax + gMax * hessA + 2.0 * spot.d1 * gradC * gradGMax;
        for (int k = 0; k < 3; ++k) {
            e0_[k] += light.colour[k] * s0;
            jacobian_.row(k) += light.colour[k] * gradS.transpose();
            halfHessian_[k] += 0.5 * std::abs(light.colour[k]) * hessS;
        }
    }
    halfHessian_ *= 1.0 + 1e-9;
    return true;
}

} // namespace pencil::pencils
