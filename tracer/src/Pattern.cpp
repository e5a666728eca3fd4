// Pattern pigments and the sky_sphere, re-derived from POV-Ray 3.7 (see Pattern.h). Each
// pattern cites what POV-Ray computes; the noise patterns use Noise.cpp.
#include "Pattern.h"

#include "Noise.h"

#include <algorithm>
#include <cmath>

namespace pencil::patterns {

namespace {

constexpr double kEpsilon = 1e-10;
constexpr double kPi = 3.1415926535897932384626;
constexpr double kTwoPi = 6.283185307179586476925286766560;

using K = Pigment::Kind;

// brick: mortar layers between bricks of brick_size, every other row offset by half a brick.
double brick(const Pigment& pg, const Vec3& p) {
    const double fudge = kEpsilon + pg.mortar;
    const double x = p.x() + fudge, y = p.y() + fudge, z = p.z() + fudge;
    const Vec3& size = pg.brickSize;
    // The fraction of v as POV-Ray takes it: v - (int)v, moved into [0, 1).
    auto fraction = [](double v) {
        v -= static_cast<double>(static_cast<int>(v));
        return v < 0.0 ? v + 1.0 : v;
    };
    if (fraction(y / size.y()) <= pg.mortar / size.y()) return 0.0;
    const double row = fraction((y / size.y()) * 0.5); // <= 0.5: odd rows
    const double mx = pg.mortar / size.x(), mz = pg.mortar / size.z();
    if (fraction(x / size.x()) <= mx && row <= 0.5) return 0.0;
    if (fraction(x / size.x() + 0.5) <= mx && row > 0.5) return 0.0;
    if (fraction(z / size.z()) <= mz && row > 0.5) return 0.0;
    if (fraction(z / size.z() + 0.5) <= mz && row <= 0.5) return 0.0;
    return 1.0;
}

// hexagon: three colours of hexagons in the x-z plane, on a 6 x 6 grid of half-triangle blocks.
double hexagon(const Vec3& p) {
    constexpr double xfactor = 0.5, zfactor = 0.866025404;
    double x = std::abs(p.x());
    double z = p.z() < 0.0 ? 5.196152424 - std::abs(p.z()) : p.z(); // no mirror across the x axis
    double xs = x / xfactor, zs = z / zfactor;
    xs -= std::floor(xs / 6.0) * 6.0;
    zs -= std::floor(zs / 6.0) * 6.0;
    const int xm = static_cast<int>(std::floor(xs)) % 6, zm = static_cast<int>(std::floor(zs)) % 6;
    double value = 0.0;
    switch (xm) {
    case 0:
    case 5: value = (zm == 0 || zm == 5) ? 0 : (zm <= 2 ? 1 : 2); break;
    case 2:
    case 3: value = zm <= 1 ? 2 : (zm <= 3 ? 0 : 1); break;
    default: { // 1, 4: blocks split by a diagonal edge
        double xl = xs - xm, zl = zs - zm;
        if ((xm + zm) % 2 == 1) xl = 1.0 - xl;
        if (xl == 0.0) xl = 0.0001;
        const bool below = zl / xl < 1.0;
        const int r = zm % 3; // 0: zm 0 or 3, 1: zm 1 or 4, 2: zm 2 or 5
        if (below) value = r == 0 ? 0 : (r == 2 ? 1 : 2);
        else value = r == 0 ? 2 : (r == 2 ? 0 : 1);
        break;
    }
    }
    return std::fmod(value, 3.0);
}

double granite(const Vec3& p, int generator) {
    double sum = 0.0, freq = 1.0;
    const Vec3 q = p * 4.0;
    for (int i = 0; i < 6; freq *= 2.0, ++i) {
        double t;
        if (generator == 1) {
            t = std::abs(0.5 - noise(q * freq, generator));
        } else {
            t = std::abs(1.0 - 2.0 * noise(q * freq, generator));
            if (t > 0.5) t = 0.5;
        }
        sum += t / freq;
    }
    return sum;
}

// wrinkles: nine octaves of noise, each clamped (for generators 2 and 3) before it is summed.
double wrinkles(const Vec3& p, int generator) {
    auto octave = [&](const Vec3& q) {
        return generator > 1 ? std::clamp(noise(q, generator) * 2.0 - 0.5, 0.0, 1.0) : noise(q, generator);
    };
    double lambda = 2.0, omega = 0.5;
    double value = octave(p);
    for (int i = 1; i < 10; ++i) {
        value += omega * octave(p * lambda);
        lambda *= 2.0;
        omega *= 0.5;
    }
    return value / 2.0;
}

// The cells crackle searches around a point's unit cube: offsets -2..2 with at most one of
// them +-2 (81 cubes), in POV-Ray's order.
struct CrackleCubes {
    int offsets[81][3];
    CrackleCubes() {
        int n = 0;
        for (int x = -2; x <= 2; ++x)
            for (int y = -2; y <= 2; ++y)
                for (int z = -2; z <= 2; ++z)
                    if ((std::abs(x) == 2) + (std::abs(y) == 2) + (std::abs(z) == 2) <= 1) {
                        offsets[n][0] = x, offsets[n][1] = y, offsets[n][2] = z;
                        ++n;
                    }
    }
};

// crackle: one random point per unit cube (IntPickInCube); the value combines the distances
// to the nearest three points by `form` in the given metric, or (solid) is the noise at the
// nearest point.
double crackle(const Pigment& pg, const Vec3& p) {
    static const CrackleCubes cubes;
    const double metric = pg.crackleMetric;
    const bool square = metric == 2, unity = metric == 1;
    const int fx = static_cast<int>(std::floor(p.x() - kEpsilon)), fy = static_cast<int>(std::floor(p.y() - kEpsilon)),
              fz = static_cast<int>(std::floor(p.z() - kEpsilon));
    Vec3 points[81];
    for (int i = 0; i < 81; ++i) {
        const int cx = fx + cubes.offsets[i][0], cy = fy + cubes.offsets[i][1], cz = fz + cubes.offsets[i][2];
        const std::size_t seed = static_cast<std::size_t>(hash3d(cx & 0xFFF, cy & 0xFFF, cz & 0xFFF));
        points[i] = Vec3(cx + patternRandom(seed), cy + patternRandom(seed + 1), cz + patternRandom(seed + 2));
    }
    auto distance = [&](const Vec3& q) {
        const Vec3 d = q - p;
        if (square) return d.x() * d.x() + d.y() * d.y() + d.z() * d.z();
        if (unity) return std::abs(d.x()) + std::abs(d.y()) + std::abs(d.z());
        return std::pow(std::abs(d.x()), metric) + std::pow(std::abs(d.y()), metric) + std::pow(std::abs(d.z()), metric);
    };
    double m1 = distance(points[0]), m2 = distance(points[1]), m3 = distance(points[2]);
    int nearest = 0;
    if (m2 < m1) std::swap(m1, m2), nearest = 1;
    if (m3 < m1) std::swap(m1, m3), nearest = 2;
    if (m3 < m2) std::swap(m2, m3);
    for (int i = 3; i < 81; ++i) {
        const double s = distance(points[i]);
        if (s < m1) {
            m3 = m2, m2 = m1, m1 = s;
            nearest = i;
        } else if (s < m2) {
            m3 = m2, m2 = s;
        } else if (s < m3) {
            m3 = s;
        }
    }
    if (const double o = pg.crackleOffset; o != 0.0) {
        const double add = square ? o * o : unity ? o : std::pow(o, metric);
        m1 += add, m2 += add, m3 += add;
    }
    const Vec3& f = pg.crackleForm;
    double t;
    if (pg.crackleSolid) t = noise(points[nearest], pg.noiseGenerator);
    else if (square) t = f.x() * std::sqrt(m1) + f.y() * std::sqrt(m2) + f.z() * std::sqrt(m3);
    else if (unity) t = f.x() * m1 + f.y() * m2 + f.z() * m3;
    else t = f.x() * std::pow(m1, 1.0 / metric) + f.y() * std::pow(m2, 1.0 / metric) + f.z() * std::pow(m3, 1.0 / metric);
    return std::max(std::min(t, 1.0), 0.0);
}

// CLIP_DENSITY: 1 at the centre falling to 0 at distance 1, 0 beyond (1 for negative values).
double clipDensity(double r) { return r < 0.0 ? 1.0 : (r > 1.0 ? 0.0 : 1.0 - r); }

double rawPattern(const Pigment& pg, const Vec3& p) {
    switch (pg.kind) {
    case K::Solid: return 0.0;
    case K::Checker: {
        long sum = static_cast<long>(std::floor(p.x() + kEpsilon)) + static_cast<long>(std::floor(p.y() + kEpsilon)) +
                   static_cast<long>(std::floor(p.z() + kEpsilon));
        return (sum & 1) ? 1.0 : 0.0;
    }
    case K::Brick: return brick(pg, p);
    case K::Hexagon: return hexagon(p);
    case K::Gradient: {
        double r = p.dot(pg.gradient);
        return r > 1.0 ? std::fmod(r, 1.0) : r;
    }
    case K::Wood: {
        // rings around the z axis, their radius disturbed by the turbulence
        Vec3 q(p.x(), p.y(), 0.0);
        if (pg.turbulence) {
            const Vec3 t = dturbulence(p, *pg.turbulence);
            q.x() += cycloidal((p.x() + t.x()) * pg.turbulence->amount.x());
            q.y() += cycloidal((p.y() + t.y()) * pg.turbulence->amount.y());
        }
        return q.norm();
    }
    case K::Marble: {
        double t = pg.turbulence ? pg.turbulence->amount.x() * turbulence(p, *pg.turbulence, pg.noiseGenerator) : 0.0;
        return p.x() + t;
    }
    case K::Onion: return std::fmod(std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z()), 1.0);
    case K::Radial:
        if (std::abs(p.x()) < 0.001 && std::abs(p.z()) < 0.001) return 0.25;
        return 0.25 + (std::atan2(p.x(), p.z()) + kPi) / kTwoPi;
    case K::Leopard: {
        double s = (std::sin(p.x()) + std::sin(p.y()) + std::sin(p.z())) / 3.0;
        return s * s;
    }
    case K::Agate: {
        static const Turbulence kDefault;
        const Turbulence& turb = pg.turbulence ? *pg.turbulence : kDefault;
        double t = pg.agateTurbulence * turbulence(p, turb, pg.noiseGenerator);
        double v = 0.5 * (cycloidal(1.3 * t + 1.1 * p.z()) + 1.0);
        if (v < 0.0) return 0.0;
        return std::pow(std::min(1.0, v), 0.77);
    }
    case K::Bozo:
    case K::Spotted: return noise(p, pg.noiseGenerator);
    case K::Granite: return granite(p, pg.noiseGenerator);
    case K::Crackle: return crackle(pg, p);
    case K::Wrinkles: return wrinkles(p, pg.noiseGenerator);
    case K::Dents: {
        double n = noise(p, pg.noiseGenerator);
        return n * n * n;
    }
    case K::Bumps: return noise(p, pg.noiseGenerator);
    case K::Planar: return clipDensity(std::abs(p.y()));
    case K::Spherical: return clipDensity(p.norm());
    case K::Cylindrical: return clipDensity(std::sqrt(p.x() * p.x() + p.z() * p.z()));
    case K::Boxed: return clipDensity(std::max(std::abs(p.x()), std::max(std::abs(p.y()), std::abs(p.z()))));
    case K::Average: return 0.0; // not a pattern: averaged in pigmentColour
    case K::Ripples:
    case K::Waves:
    case K::Quilted: return 0.0; // only in normals, which displace the normal themselves (NormalPattern)
    }
    return 0.0;
}

} // namespace

// Warp_EPoint: the inverse transform, then the classic turbulence (which marble and wood
// apply inside their own pattern instead).
Vec3 warp(const Pigment& pg, const Vec3& point) {
    const auto& inv = pg.transform.inverse;
    Vec3 p = inv.block<3, 3>(0, 0) * point + inv.block<3, 1>(0, 3);
    if (pg.turbulence && pg.kind != K::Marble && pg.kind != K::Wood && !pg.turbulence->amount.isZero(0)) {
        const Vec3 t = dturbulence(p, *pg.turbulence);
        p += t.cwiseProduct(pg.turbulence->amount);
    }
    return p;
}

namespace {

Colour mix(const Colour& a, const Colour& b, double f) {
    return Colour{a.red + f * (b.red - a.red), a.green + f * (b.green - a.green), a.blue + f * (b.blue - a.blue),
                  a.filter + f * (b.filter - a.filter), a.transmit + f * (b.transmit - a.transmit)};
}

} // namespace

double patternValue(const Pigment& pg, const Vec3& p) {
    double value = rawPattern(pg, p);
    if (pg.frequency != 0.0) value = std::fmod(value * pg.frequency + pg.phase, 1.00001);
    if (value < 0.0) value -= std::floor(value);
    switch (pg.wave) {
    case Pigment::Wave::Ramp: break;
    case Pigment::Wave::Sine: value = (1.0 + cycloidal(value)) * 0.5; break;
    case Pigment::Wave::Triangle: value = triangleWave(value); break;
    case Pigment::Wave::Scallop: value = std::abs(cycloidal(value * 0.5)); break;
    case Pigment::Wave::Cubic: value = value * value * (-2.0 * value + 3.0); break;
    case Pigment::Wave::Poly: value = std::pow(value, pg.exponent); break;
    }
    return value;
}

Colour pigmentColour(const Pigment& pg, const Vec3& point) {
    if (pg.kind == K::Solid) return pg.colour;
    const Vec3 p = warp(pg, point);
    if (pg.kind == K::Average) {
        // Do_Average_Pigments: the entries' colours weighted by their values (summed as floats)
        Colour sum{};
        float total = 0.0f;
        for (const BlendEntry& e : pg.map) {
            const Colour c = e.pigment ? pigmentColour(*e.pigment, p) : e.colour;
            const double w = e.value;
            sum = Colour{sum.red + c.red * w, sum.green + c.green * w, sum.blue + c.blue * w,
                         sum.filter + c.filter * w, sum.transmit + c.transmit * w};
            total += e.value;
        }
        const double t = total;
        return Colour{sum.red / t, sum.green / t, sum.blue / t, sum.filter / t, sum.transmit / t};
    }
    if (pg.map.empty()) return pg.checker[patternValue(pg, p) != 0.0 ? 1 : 0];
    const double value = patternValue(pg, p);
    const auto [prev, cur] = searchBlendMap(pg.map, value);
    auto colourOf = [&](const BlendEntry& e) { return e.pigment ? pigmentColour(*e.pigment, p) : e.colour; };
    const Colour c = colourOf(*cur);
    if (prev == cur) return c;
    const double f = (value - prev->value) / (static_cast<double>(cur->value) - prev->value);
    return mix(colourOf(*prev), c, f);
}

Rgb skyColour(const SkySphere& sky, const Vec3& direction, const Rgb& background, bool legacy) {
    const auto& inv = sky.transform.inverse;
    const Vec3 p = inv.block<3, 3>(0, 0) * direction + inv.block<3, 1>(0, 3);
    Rgb col = Rgb::Zero();
    if (legacy) {
        // 3.6: filter and transmit multiply through the layers, the background shows through both.
        Colour through{1, 1, 1, 1, 1};
        double trans = 1.0;
        for (auto it = sky.pigments.rbegin(); it != sky.pigments.rend(); ++it) {
            const Colour c = pigmentColour(*it, p);
            col += c.rgb() * (trans * (1.0 - c.filter - c.transmit));
            through = Colour{through.red * c.red, through.green * c.green, through.blue * c.blue,
                             through.filter * c.filter, through.transmit * c.transmit};
            trans = std::abs(through.filter) + std::abs(through.transmit);
        }
        col *= sky.emission;
        return col + background * (through.rgb() * through.filter + through.transmit);
    }
    // 3.7: each layer as a layered texture, the background a last opaque layer.
    Rgb filter = Rgb::Ones();
    for (auto it = sky.pigments.rbegin(); it != sky.pigments.rend(); ++it) {
        const Colour c = pigmentColour(*it, p);
        col += c.rgb() * (1.0 - c.filter - c.transmit) * filter * sky.emission;
        filter *= c.rgb() * c.filter + c.transmit;
    }
    return col + background * filter;
}

} // namespace pencil::patterns
