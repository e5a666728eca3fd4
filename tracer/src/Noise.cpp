// POV-Ray 3.7's noise, re-derived (see Noise.h). The lattice hash is a permutation of 0..4095
// shuffled by POV-Ray's linear congruential generator; each lattice point picks four values
// (a constant and a gradient) from a fixed table of 267 random numbers, the constant halved.
#include "Noise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>

namespace pencil::patterns {

namespace {

constexpr double kEpsilon = 1e-10;
constexpr double kTwoPi = 6.283185307179586476925286766560;

// POV-Ray's RTable (texture.cpp): the random values at even indices; the odd ones are the
// halves of the value before them.
constexpr double kRandom[267] = {
    -1, 0.604974, -0.937102, 0.414115, 0.576226, -0.0161593, 0.432334, 0.103685,
    0.590539, 0.0286412, 0.46981, -0.84622, -0.0734112, -0.304097, -0.40206, -0.210132,
    -0.919127, 0.652033, -0.83151, -0.183948, -0.671107, 0.852476, 0.043595, -0.404532,
    0.75494, -0.335653, 0.618433, 0.605707, 0.708583, -0.477195, 0.899474, 0.490623,
    0.221729, -0.400381, -0.853727, -0.932586, 0.659113, 0.961303, 0.325948, -0.750851,
    0.842466, 0.734401, -0.649866, 0.394491, -0.466056, -0.434073, 0.109026, 0.0847028,
    -0.738857, 0.241505, 0.16228, -0.71426, -0.883665, -0.150408, -0.90396, -0.686549,
    -0.785214, 0.488548, 0.0246433, 0.142473, -0.602136, 0.375845, -0.00779736, 0.498955,
    -0.268147, 0.856382, -0.386007, -0.596094, -0.867735, -0.570977, -0.914366, 0.28896,
    0.672206, -0.233783, 0.94815, 0.895262, 0.343252, -0.173388, -0.767971, -0.314748,
    0.824308, -0.342092, 0.721431, -0.24004, -0.63653, 0.553277, 0.376272, 0.158984,
    -0.452659, 0.396323, -0.420676, -0.454154, 0.122179, 0.295857, 0.0664225, -0.202075,
    -0.724788, 0.453513, 0.224567, -0.908812, 0.176349, -0.320516, -0.697139, 0.742702,
    -0.900786, 0.471489, -0.133532, 0.119127, -0.889769, -0.23183, -0.669673, -0.046891,
    -0.803433, -0.966735, 0.475578, -0.652644, 0.0112459, -0.730007, 0.128283, 0.145647,
    -0.619318, 0.272023, 0.392966, 0.646418, -0.0207675, -0.315908, 0.480797, 0.535668,
    -0.250172, -0.83093, -0.653773, -0.443809, 0.119982, -0.897642, 0.89453, 0.165789,
    0.633875, -0.886839, 0.930877, -0.537194, 0.587732, 0.722011, -0.209461, -0.0424659,
    -0.814267, -0.919432, 0.280262, -0.66302, -0.558099, -0.537469, -0.598779, 0.929656,
    -0.170794, -0.537163, 0.312581, 0.959442, 0.722652, 0.499931, 0.175616, -0.534874,
    -0.685115, 0.444999, 0.17171, 0.108202, -0.768704, -0.463828, 0.254231, 0.546014,
    0.869474, 0.875212, -0.944427, 0.130724, -0.110185, 0.312184, -0.33138, -0.629206,
    0.0606546, 0.722866, -0.0979477, 0.821561, 0.0931258, -0.972808, 0.0318151, -0.867033,
    -0.387228, 0.280995, -0.218189, -0.539178, -0.427359, -0.602075, 0.311971, 0.277974,
    0.773159, 0.592493, -0.0331884, -0.630854, -0.269947, 0.339132, 0.581079, 0.209461,
    -0.317433, -0.284993, 0.181323, 0.341634, 0.804959, -0.229572, -0.758907, -0.336721,
    0.605463, -0.991272, -0.0188754, -0.300191, 0.368307, -0.176135, -0.3832, -0.749569,
    0.62356, -0.573938, 0.278309, -0.971313, 0.839994, -0.830686, 0.439078, 0.66128,
    0.694514, 0.0565042, 0.54342, -0.438804, -0.0228428, -0.687068, 0.857267, 0.301991,
    -0.494255, -0.941039, 0.775509, 0.410575, -0.362081, -0.671534, -0.348379, 0.932433,
    0.886442, 0.868681, -0.225666, -0.062211, -0.0976425, -0.641444, -0.848112, 0.724697,
    0.473503, 0.998749, 0.174701, 0.559625, -0.029099, -0.337392, -0.958129, -0.659785,
    0.236042, -0.246937, 0.659449, -0.027512, 0.821897, -0.226215, 0.0181735, 0.500481,
    -0.420127, -0.427878, 0.566186,
};

// The generator POV-Ray uses for its tables: x' = x * 1812433253 + 12345 (32-bit), giving
// bits 16..30.
struct TableRandom {
    std::uint32_t state;
    int next() {
        state = state * 1812433253u + 12345u;
        return static_cast<int>((state >> 16) & 0x7FFF);
    }
};

struct Tables {
    std::array<unsigned short, 8192> hash{};
    std::array<double, 534> r{};       // RTable with its halves
    std::array<int, 2 * 2049> perm{};  // noise_generator 3
    std::array<Vec3, 2 * 2049> grad{};
    std::array<double, 32768> rands{};  // patternRandom

    Tables() {
        for (int i = 0; i < 4096; ++i) hash[i] = static_cast<unsigned short>(i);
        TableRandom rnd{0};
        for (int i = 4095; i >= 0; --i) {
            int j = rnd.next() % 4096;
            std::swap(hash[i], hash[j]);
        }
        for (int i = 0; i < 4096; ++i) hash[4096 + i] = hash[i];
        for (int i = 0; i < 267; ++i) {
            r[2 * i] = kRandom[i];
            r[2 * i + 1] = kRandom[i] * 0.5;
        }
        // Gradients uniform on the unit sphere (rejection sampling), then a permutation.
        TableRandom g{1};
        constexpr int n = 2048;
        for (int i = 0; i < n; ++i) {
            Vec3 v;
            double s;
            do {
                for (int k = 0; k < 3; ++k) v[k] = static_cast<double>(g.next() % (n << 1) - n) / n;
                s = v.squaredNorm();
            } while (s > 1.0 || s < 1.0e-5);
            grad[i] = v * (1.0 / std::sqrt(s));
        }
        for (int i = 0; i < n; ++i) perm[i] = i;
        for (int i = n; i > 0; i -= 2) {
            int k = perm[i];
            int j = g.next() % n;
            perm[i] = perm[j];
            perm[j] = k;
        }
        for (int i = 0; i < n + 2; ++i) {
            perm[n + i] = perm[i];
            grad[n + i] = grad[i];
        }
        // boost's uniform_real over mt19937: (x - min) / (max - min + 1) * (1 - 0) + 0
        std::mt19937 mt;
        for (double& v : rands) v = static_cast<double>(mt()) / 4294967296.0;
    }
};

const Tables& tables() {
    static const Tables t;
    return t;
}

double scurve(double t) { return t * t * (3.0 - 2.0 * t); }

// One axis of the lattice: the cell index (wrapped to 12 bits from -10000) and the offset.
struct Axis {
    int cell;
    double offset;
    explicit Axis(double x) {
        int tmp = x >= 0 ? static_cast<int>(x) : static_cast<int>(x - (1 - kEpsilon));
        cell = (tmp + 10000) & 0xFFF;
        offset = x - tmp;
    }
};

// Weighted contribution of one lattice point: w * (c/2 + gx x + gy y + gz z).
double term(const double* m, double w, double x, double y, double z) {
    return w * (m[1] + m[2] * x + m[4] * y + m[6] * z);
}

struct Lattice {
    const Tables& t = tables();
    Axis ax, ay, az;
    double sx, sy, sz, tx, ty, tz;
    int h00, h10, h01, h11; // hashes of the (x, y) corners
    explicit Lattice(const Vec3& p) : ax(p.x()), ay(p.y()), az(p.z()) {
        sx = scurve(ax.offset), sy = scurve(ay.offset), sz = scurve(az.offset);
        tx = 1 - sx, ty = 1 - sy, tz = 1 - sz;
        h00 = t.hash[t.hash[ax.cell] ^ ay.cell];
        h10 = t.hash[t.hash[ax.cell + 1] ^ ay.cell];
        h01 = t.hash[t.hash[ax.cell] ^ (ay.cell + 1)];
        h11 = t.hash[t.hash[ax.cell + 1] ^ (ay.cell + 1)];
    }
    const double* entry(int h, int dz) const { return &t.r[(t.hash[h ^ (az.cell + dz)] & 0xFF) * 2]; }
};

double solidNoise(const Vec3& p) {
    const Tables& t = tables();
    int b0[3], b1[3];
    double r0[3], r1[3];
    for (int i = 0; i < 3; ++i) {
        double v = p[i] + 10000000.023157213;
        int it = static_cast<int>(std::floor(v));
        b0[i] = it & 2047;
        b1[i] = (b0[i] + 1) & 2047;
        r0[i] = v - it;
        r1[i] = r0[i] - 1.0;
    }
    int i = t.perm[b0[0]], j = t.perm[b1[0]];
    int b00 = t.perm[i + b0[1]], b10 = t.perm[j + b0[1]], b01 = t.perm[i + b1[1]], b11 = t.perm[j + b1[1]];
    double sx = scurve(r0[0]), sy = scurve(r0[1]), sz = scurve(r0[2]);
    auto at = [&](int g, double rx, double ry, double rz) {
        const Vec3& q = t.grad[g];
        return rx * q.x() + ry * q.y() + rz * q.z();
    };
    auto lerp = [](double s, double a, double b) { return a + s * (b - a); };
    double a = lerp(sx, at(b00 + b0[2], r0[0], r0[1], r0[2]), at(b10 + b0[2], r1[0], r0[1], r0[2]));
    double b = lerp(sx, at(b01 + b0[2], r0[0], r1[1], r0[2]), at(b11 + b0[2], r1[0], r1[1], r0[2]));
    double c = lerp(sy, a, b);
    a = lerp(sx, at(b00 + b1[2], r0[0], r0[1], r1[2]), at(b10 + b1[2], r1[0], r0[1], r1[2]));
    b = lerp(sx, at(b01 + b1[2], r0[0], r1[1], r1[2]), at(b11 + b1[2], r1[0], r1[1], r1[2]));
    double d = lerp(sy, a, b);
    return lerp(sz, c, d);
}

} // namespace

double noise(const Vec3& p, int generator) {
    if (generator == 3) {
        // POV-Ray's correction of the gradient noise's bias, then clamped.
        double sum = 0.5 * (1.59 * solidNoise(p) + 0.985);
        return std::clamp(sum, 0.0, 1.0);
    }
    const Lattice l(p);
    const double x0 = l.ax.offset, y0 = l.ay.offset, z0 = l.az.offset;
    const double x1 = x0 - 1, y1 = y0 - 1, z1 = z0 - 1;
    const double txty = l.tx * l.ty, sxty = l.sx * l.ty, txsy = l.tx * l.sy, sxsy = l.sx * l.sy;
    double sum = term(l.entry(l.h00, 0), txty * l.tz, x0, y0, z0);
    sum += term(l.entry(l.h10, 0), sxty * l.tz, x1, y0, z0);
    sum += term(l.entry(l.h01, 0), txsy * l.tz, x0, y1, z0);
    sum += term(l.entry(l.h11, 0), sxsy * l.tz, x1, y1, z0);
    sum += term(l.entry(l.h00, 1), txty * l.sz, x0, y0, z1);
    sum += term(l.entry(l.h10, 1), sxty * l.sz, x1, y0, z1);
    sum += term(l.entry(l.h01, 1), txsy * l.sz, x0, y1, z1);
    sum += term(l.entry(l.h11, 1), sxsy * l.sz, x1, y1, z1);
    if (generator == 2) {
        // maps the measured range [-1.05242, 0.988997] onto [0, 1]
        sum += 1.05242;
        sum *= 0.48985582;
    } else {
        sum += 0.5;
    }
    return std::clamp(sum, 0.0, 1.0);
}

Vec3 dnoise(const Vec3& p) {
    const Lattice l(p);
    const double x0 = l.ax.offset, y0 = l.ay.offset, z0 = l.az.offset;
    const double x1 = x0 - 1, y1 = y0 - 1, z1 = z0 - 1;
    const double txty = l.tx * l.ty, sxty = l.sx * l.ty, txsy = l.tx * l.sy, sxsy = l.sx * l.sy;
    Vec3 r = Vec3::Zero();
    bool firstCorner = true;
    // The three components use consecutive table entries; POV-Ray visits the corners in this order.
    auto corner = [&](int h, int dz, double w, double x, double y, double z) {
        const double* m = l.entry(h, dz);
        for (int k = 0; k < 3; ++k, m += 8) {
            double v = term(m, w, x, y, z);
            r[k] = firstCorner ? v : r[k] + v;
        }
        firstCorner = false;
    };
    corner(l.h00, 0, txty * l.tz, x0, y0, z0);
    corner(l.h10, 0, sxty * l.tz, x1, y0, z0);
    corner(l.h11, 0, sxsy * l.tz, x1, y1, z0);
    corner(l.h01, 0, txsy * l.tz, x0, y1, z0);
    corner(l.h01, 1, txsy * l.sz, x0, y1, z1);
    corner(l.h11, 1, sxsy * l.sz, x1, y1, z1);
    corner(l.h10, 1, sxty * l.sz, x1, y0, z1);
    corner(l.h00, 1, txty * l.sz, x0, y0, z1);
    return r;
}

// POV-Ray keeps a turbulence's lambda and omega as floats (TURB's SNGL fields), and its octave
// loops scale by those: 2.425 is 2.4249999523 there, which moves the higher octaves' noise by
// 1e-7 and a wood grain's colour by up to 3e-4 (woods.inc's T_Wood35, lambda 2.425).
namespace {
double storedAsFloat(double v) { return static_cast<double>(static_cast<float>(v)); }
} // namespace

double turbulence(const Vec3& p, const Turbulence& turb, int generator) {
    double value;
    if (generator > 1) value = std::clamp(2.0 * noise(p, generator) - 0.5, 0.0, 1.0);
    else value = noise(p, generator);
    const double lambda = storedAsFloat(turb.lambda), omega = storedAsFloat(turb.omega);
    double l = lambda, o = omega;
    for (int i = 2; i <= turb.octaves; ++i) {
        Vec3 q = p * l;
        if (generator > 1) value += o * (2.0 * noise(q, generator) - 0.5);
        else value += o * noise(q, generator);
        if (i < turb.octaves) {
            l *= lambda;
            o *= omega;
        }
    }
    return value;
}

Vec3 dturbulence(const Vec3& p, const Turbulence& turb) {
    Vec3 result = dnoise(p);
    const double lambda = storedAsFloat(turb.lambda), omega = storedAsFloat(turb.omega);
    double l = lambda, o = omega;
    for (int i = 2; i <= turb.octaves; ++i) {
        Vec3 v = dnoise(p * l);
        result.x() += o * v.x();
        result.y() += o * v.y();
        result.z() += o * v.z();
        if (i < turb.octaves) {
            l *= lambda;
            o *= omega;
        }
    }
    return result;
}

int hash3d(int a, int b, int c) {
    const auto& h = tables().hash;
    return h[h[h[a & 0xfff] ^ (b & 0xfff)] ^ (c & 0xfff)];
}

double patternRandom(std::size_t index) { return tables().rands[index % 32768]; }

double cycloidal(double v) {
    if (v >= 0.0) return std::sin((v - std::floor(v)) * 50000.0 / 50000.0 * kTwoPi);
    return 0.0 - std::sin((0.0 - (v + std::floor(0.0 - v))) * 50000.0 / 50000.0 * kTwoPi);
}

double triangleWave(double v) {
    double offset = v >= 0.0 ? v - std::floor(v) : v + 1.0 + std::floor(std::abs(v));
    return offset >= 0.5 ? 2.0 * (1.0 - offset) : 2.0 * offset;
}

} // namespace pencil::patterns
