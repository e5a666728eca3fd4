#include "ShadingBound.h"

#include "ExactTracer.h"

#include <algorithm>
#include <cmath>

namespace pencil::pencils {

namespace {

using exact::kEpsilon;

// A closed interval of reals, enough arithmetic for products of the lighting terms.
struct Interval {
    double lo = 0, hi = 0;
    static Interval of(double a, double b) { return {std::min(a, b), std::max(a, b)}; }
    Interval operator*(const Interval& o) const {
        double p[4] = {lo * o.lo, lo * o.hi, hi * o.lo, hi * o.hi};
        return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
    }
    Interval operator+(const Interval& o) const { return {lo + o.lo, hi + o.hi}; }
    Interval withZero() const { return {std::min(lo, 0.0), std::max(hi, 0.0)}; }
};

double spotFactor(const LightSource& light, double cosTheta) {
    if (!light.spotlight) return 1.0;
    if (cosTheta <= 0.0) return 0.0;
    double a = std::pow(cosTheta, light.tightness);
    double cosRadius = std::cos(light.radius * M_PI / 180.0), cosFalloff = std::cos(light.falloff * M_PI / 180.0);
    if (cosRadius > 0.0 && cosTheta < cosRadius) {
        double p = cosTheta < cosFalloff ? 0.0 : (cosTheta - cosFalloff) / (cosRadius - cosFalloff);
        a *= cosTheta < cosFalloff ? 0.0 : (3 - 2 * p) * p * p;
    }
    return a;
}

double fadeFactor(const LightSource& light, double distance) {
    if (light.fadePower > 0.0 && std::abs(light.fadeDistance) > kEpsilon)
        return 2.0 / (1.0 + std::pow(std::max(distance, 0.0) / light.fadeDistance, light.fadePower));
    return 1.0;
}

// A nondecreasing function of a cosine over [c - dc, c + dc], clamped to [-1, 1].
template <class F>
Interval monotone(F f, double c, double dc) {
    return Interval::of(f(std::clamp(c - dc, -1.0, 1.0)), f(std::clamp(c + dc, -1.0, 1.0)));
}

} // namespace

bool lightingErrorBound(const std::vector<LightSource>& lights, const Finish& finish, const Rgb& pigment, double att,
                        const ShadingPoint& at, Rgb& bound) {
    bound = Rgb::Zero();
    if (finish.diffuse == 0.0 && finish.specular == 0.0 && finish.phong == 0.0) return true;
    const Vec3& n = at.normal;
    const Vec3& d = at.view;
    const double dp = at.pointError, dn = at.normalError;
    for (const LightSource& light : lights) {
        Vec3 toLight = light.position - at.point;
        double distance = toLight.norm();
        if (!(dp < 0.5 * distance)) return false;
        Vec3 L = toLight / distance;
        double dL = 2.0 * dp / distance; // |change of L| for a point moved by dp
        Vec3 spotDir = (light.pointAt - light.position).normalized();
        if (light.parallel) {
            distance *= -spotDir.dot(L);
            L = -spotDir;
            dL = 0.0;
        }
        // Attenuation: the spot factor grows with the cosine to the spot axis, fade falls with distance.
        double cosSpot = -L.dot(spotDir);
        auto spot = [&](double c) { return spotFactor(light, c); };
        Interval a = monotone(spot, cosSpot, dL) *
                     Interval::of(fadeFactor(light, distance + dp), fadeFactor(light, std::max(0.0, distance - dp)));
        double aNominal = spotFactor(light, cosSpot) * fadeFactor(light, distance);
        double colourMax = light.colour.abs().maxCoeff();
        if (a.hi * colourMax < kEpsilon) continue; // off for every point in reach
        bool mayBeOff = a.lo * colourMax < kEpsilon;

        double cosLight = n.dot(L), dc = dn + dL;
        if (cosLight + dc < kEpsilon) continue; // behind the surface for every point in reach
        mayBeOff = mayBeOff || cosLight - dc < kEpsilon;

        // Diffuse, then the highlights (none from shadowless lights), each per channel.
        auto diffuse = [&](double c) {
            c = std::max(c, 0.0);
            return finish.brilliance != 1.0 ? std::pow(c, finish.brilliance) : c;
        };
        Interval dI = monotone(diffuse, cosLight, dc);
        double dNominal = diffuse(cosLight);
        Interval hI{0, 0};
        double hNominal = 0;
        if (!light.shadowless) {
            if (finish.phong > 0.0) {
                Vec3 r = d - 2.0 * d.dot(n) * n;
                auto phong = [&](double c) {
                    return c > 0.0 && (finish.phongSize < 60 || c > 0.0008) ? finish.phong * std::pow(c, finish.phongSize) : 0.0;
                };
                double c = r.dot(L);
                hI = hI + monotone(phong, c, 4.0 * dn + dL);
                hNominal += phong(c);
            }
            if (finish.specular > 0.0) {
                Vec3 h = 0.5 * (-d + L);
                double hl = h.norm(), hMin = hl - 0.5 * dL;
                if (hMin < 1e-6) return false;
                auto specular = [&](double c) { return c > 0.0 ? finish.specular * std::pow(c, 1.0 / finish.roughness) : 0.0; };
                double c = h.dot(n) / hl;
                hI = hI + monotone(specular, c, dn + dL / hMin);
                hNominal += specular(c);
            }
        }
        for (int k = 0; k < 3; ++k) {
            Interval lc = Interval::of(light.colour[k], light.colour[k]) * a;
            double lcNominal = light.colour[k] * aNominal;
            Interval total = lc * dI * Interval::of(finish.diffuse * att * pigment[k], finish.diffuse * att * pigment[k]);
            double nominal = lcNominal * dNominal * finish.diffuse * att * pigment[k];
            if (!light.shadowless && (finish.phong > 0.0 || finish.specular > 0.0)) {
                // The metallic tint 1 + m (1 - F) (rgb - 1) is monotone in n.L.
                Interval tint{1, 1};
                double tintNominal = 1;
                if (finish.metallic > 0.0) {
                    auto t = [&](double c) { return 1.0 + finish.metallic * (1.0 - exact::metallicF(c)) * (pigment[k] - 1.0); };
                    tint = Interval::of(t(std::clamp(cosLight - dc, -1.0, 1.0)), t(std::clamp(cosLight + dc, -1.0, 1.0)));
                    tintNominal = t(cosLight);
                }
                total = total + lc * tint * hI;
                nominal += lcNominal * tintNominal * hNominal;
            }
            if (mayBeOff) total = total.withZero();
            bound[k] += std::max(total.hi - nominal, nominal - total.lo);
        }
    }
    return std::isfinite(bound.sum());
}

} // namespace pencil::pencils
