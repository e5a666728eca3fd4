#include "NormalPattern.h"

#include "Noise.h"
#include "Pattern.h"

#include <cmath>
#include <cstdint>

namespace pencil::patterns {

namespace {

using K = Normal::Kind;

// The four directions of a regular tetrahedron along which a pattern's slope is sampled, as
// POV-Ray writes them (Pyramid_Vect).
const Vec3 kPyramid[4] = {Vec3(0.942809041, -0.333333333, 0.0), Vec3(-0.471404521, -0.333333333, 0.816496581),
                          Vec3(-0.471404521, -0.333333333, -0.816496581), Vec3(0.0, 1.0, 0.0)};

// Warp_Normal: a world normal into pattern space (the transpose of the pattern transform's
// linear part, MInvTransNormal), normalised before and after unless no_bump_scale.
Vec3 intoPattern(const Normal& n, Vec3 v) {
    if (!n.noBumpScale) v.normalize();
    v = n.pattern.transform.matrix.block<3, 3>(0, 0).transpose() * v;
    if (!n.noBumpScale) v.normalize();
    return v;
}

// UnWarp_Normal: back to world space by the inverse transpose (MTransNormal).
Vec3 outOfPattern(const Normal& n, Vec3 v) {
    if (!n.noBumpScale) v.normalize();
    v = n.pattern.transform.inverse.block<3, 3>(0, 0).transpose() * v;
    if (!n.noBumpScale) v.normalize();
    return v;
}

// Do_Slope_Map with Hermite_Cubic: the value through the slope_map, a cubic between the two
// entries around it that meets their heights with their slopes.
double slopeMapped(const Normal& n, double value) {
    if (n.slopeMap.empty()) return value;
    const auto [prev, cur] = searchBlendMap(n.slopeMap, value);
    if (prev == cur) return cur->height;
    const double t = (value - prev->value) / (static_cast<double>(cur->value) - prev->value);
    const double tt = t * t, ttt = tt * t;
    double rv = ttt * (prev->slope + cur->slope + 2.0 * (prev->height - cur->height));
    rv += -tt * (2.0 * prev->slope + cur->slope + 3.0 * (prev->height - cur->height));
    rv += t * prev->slope + prev->height;
    return rv;
}

// quilt_cubic: the Bezier cubic through 0 and 1 with the two control values, scaled by
// POV-Ray's INV_SQRT_3_4 constant.
double quiltCubic(double t, double p1, double p2) {
    const double it = 1.0 - t, itsqrd = it * it, tsqrd = t * t, tcubed = t * tsqrd;
    return (tcubed + 3.0 * t * itsqrd * p1 + 3.0 * tsqrd * it * p2) * 1.154700538;
}

// Perturb_Normal: `v` (a world normal) displaced by the normal at `point` (in the space the
// normal's transform starts from).
void perturb(const Normal& n, Vec3& v, const Vec3& point, const WaveSources& waves) {
    const double amount = n.amount;
    if (n.kind == K::Map) {
        const Vec3 p = warp(n.pattern, point);
        const double value = patternValue(n.pattern, p);
        const auto [prev, cur] = searchBlendMap(n.normalMap, value);
        v = intoPattern(n, v);
        Vec3 other = v;
        perturb(*cur->normal, v, p, waves);
        if (prev != cur) {
            perturb(*prev->normal, other, p, waves);
            const double f = (value - prev->value) / (static_cast<double>(cur->value) - prev->value);
            v = (1.0 - f) * other + f * v;
        }
        v = outOfPattern(n, v).normalized();
        return;
    }
    v = intoPattern(n, v);
    const Vec3 p = warp(n.pattern, point);
    switch (n.kind) {
    case K::Bumps: v += amount * dnoise(p); break;
    case K::Dents: {
        const double d = noise(p, n.pattern.noiseGenerator);
        v += (d * d * d * amount) * dnoise(p);
        break;
    }
    case K::Wrinkles: {
        Vec3 sum = Vec3::Zero();
        double scale = 1.0;
        for (int i = 0; i < 10; scale *= 2.0, ++i) {
            const Vec3 d = dnoise(p * scale);
            for (int k = 0; k < 3; ++k) sum[k] += std::abs(d[k] / scale);
        }
        v += amount * sum;
        break;
    }
    case K::Ripples:
    case K::Waves: {
        const std::size_t count = waves.sources.size();
        for (std::size_t i = 0; i < count; ++i) {
            const Vec3 d = p - waves.sources[i];
            double length = d.norm();
            if (length == 0.0) length = 1.0;
            double scalar;
            if (n.kind == K::Ripples) {
                scalar = cycloidal(length * n.pattern.frequency + n.pattern.phase) * amount;
            } else {
                const double f = waves.frequencies[i];
                scalar = cycloidal(length * n.pattern.frequency * f + n.pattern.phase) * amount / f;
            }
            v += (scalar / (length * static_cast<double>(count))) * d;
        }
        break;
    }
    case K::Quilted: {
        Vec3 q;
        for (int k = 0; k < 3; ++k) q[k] = p[k] - std::floor(p[k]) - 0.5;
        q *= quiltCubic(q.norm(), n.control0, n.control1);
        v += amount * q;
        break;
    }
    case K::Slope: {
        // Four samples of the pattern around the point, each pushing the normal away from its
        // direction by the pattern's value (POV-Ray's "fudge factor" -5, and 0.02 / accuracy
        // keeping the slope independent of the spacing).
        const double a = amount * -5.0 * (0.02 / static_cast<double>(n.accuracy));
        for (const Vec3& dir : kPyramid) {
            const Vec3 sample = p + static_cast<double>(n.accuracy) * dir;
            const double value = slopeMapped(n, patternValue(n.pattern, sample));
            v += (value * a) * dir;
        }
        break;
    }
    case K::Map: break; // above
    }
    v = outOfPattern(n, v);
}

} // namespace

WaveSources::WaveSources(int count) {
    // Initialize_Waves: unit vectors of the vector noise at (i, 0, 0), and frequencies from
    // POV-Ray's linear congruential generator (32-bit wrap-around, as its int holds it).
    std::uint32_t next = static_cast<std::uint32_t>(-560851967);
    for (int i = 0; i < count; ++i) {
        sources.push_back(dnoise(Vec3(i, 0.0, 0.0)).normalized());
        next = next * 1812433253u + 12345u;
        const int r = static_cast<int>(next) >> 16;
        frequencies.push_back(static_cast<double>(r & 0x7FFF) * 0.000030518509476 + 0.01);
    }
}

Vec3 perturbedNormal(const Normal& normal, const Vec3& raw, const Vec3& point, const WaveSources& waves) {
    Vec3 v = raw;
    perturb(normal, v, point, waves);
    if (normal.noBumpScale) v.normalize();
    return v;
}

} // namespace pencil::patterns
