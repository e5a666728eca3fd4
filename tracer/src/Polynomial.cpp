#include "Polynomial.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pencil::exact {

namespace {

constexpr double kSmallEnough = 1e-10; // a coefficient this small counts as zero
constexpr double kRelError = 1e-12;    // Sturm: relative width of a refined root's bracket
constexpr double kFarthest = 1e7;      // Sturm: roots are sought in [0, kFarthest] (MAX_DISTANCE)
constexpr int kMaxIterations = 50;     // Sturm bisections per interval, as POV-Ray bounds them

// x[0] t^2 + x[1] t + x[2]: a discriminant within 1e-10 of zero is one (double) root.
int quadratic(const double* x, double* y) {
    double a = x[0], b = -x[1], c = x[2];
    if (a == 0.0) {
        if (b == 0.0) return 0;
        y[0] = c / b;
        return 1;
    }
    b /= a;
    c /= a;
    double d = b * b - 4.0 * c;
    if (d > -kSmallEnough && d < kSmallEnough) {
        y[0] = 0.5 * b;
        return 1;
    }
    if (d < 0.0) return 0;
    d = std::sqrt(d);
    y[0] = 0.5 * (b + d);
    y[1] = 0.5 * (b - d);
    return 2;
}

// Cardano/Viete: three real roots by the trigonometric form, else the one real root.
int cubic(const double* x, double* y) {
    if (x[0] == 0.0) return quadratic(x + 1, y);
    double a1 = x[1], a2 = x[2], a3 = x[3];
    if (x[0] != 1.0) {
        a1 /= x[0];
        a2 /= x[0];
        a3 /= x[0];
    }
    const double a1sq = a1 * a1;
    const double Q = (a1sq - 3.0 * a2) / 9.0;
    const double R = (a1 * (a1sq - 4.5 * a2) + 13.5 * a3) / 27.0;
    const double Q3 = Q * Q * Q, R2 = R * R;
    const double shift = a1 / 3.0;
    if (Q3 - R2 >= 0.0) {
        const double theta = std::acos(R / std::sqrt(Q3)) / 3.0;
        const double s = -2.0 * std::sqrt(Q);
        y[0] = s * std::cos(theta) - shift;
        y[1] = s * std::cos(theta + 2.0943951023931954923084) - shift;
        y[2] = s * std::cos(theta + 4.1887902047863909846168) - shift;
        return 3;
    }
    const double s = std::pow(std::sqrt(R2 - Q3) + std::abs(R), 1.0 / 3.0);
    y[0] = (R < 0 ? 1.0 : -1.0) * (s + Q / s) - shift;
    return 1;
}

// Ferrari: one root z of the resolvent cubic splits the depressed quartic into two quadratics.
int quartic(const double* x, double* out) {
    double c1 = x[1], c2 = x[2], c3 = x[3], c4 = x[4];
    if (x[0] != 1.0) {
        c1 /= x[0];
        c2 /= x[0];
        c3 /= x[0];
        c4 /= x[0];
    }
    const double c12 = c1 * c1;
    double p = -0.375 * c12 + c2;
    const double q = 0.125 * c12 * c1 - 0.5 * c1 * c2 + c3;
    const double r = -0.01171875 * c12 * c12 + 0.0625 * c12 * c2 - 0.25 * c1 * c3 + c4;
    const double resolvent[4] = {1.0, -0.5 * p, -r, 0.5 * r * p - 0.125 * q * q};
    double roots[3];
    if (cubic(resolvent, roots) == 0) return 0;
    const double z = roots[0];
    double d1 = 2.0 * z - p, d2;
    if (d1 < 0.0) {
        if (d1 <= -kSmallEnough) return 0;
        d1 = 0.0;
    }
    if (d1 < kSmallEnough) {
        d2 = z * z - r;
        if (d2 < 0.0) return 0;
        d2 = std::sqrt(d2);
    } else {
        d1 = std::sqrt(d1);
        d2 = 0.5 * q / d1;
    }
    const double q1 = d1 * d1, q2 = -0.25 * c1;
    int n = 0;
    p = q1 - 4.0 * (z - d2);
    if (p == 0) {
        out[n++] = -0.5 * d1 - q2;
    } else if (p > 0) {
        p = std::sqrt(p);
        out[n++] = -0.5 * (d1 + p) + q2;
        out[n++] = -0.5 * (d1 - p) + q2;
    }
    p = q1 - 4.0 * (z + d2);
    if (p == 0) {
        out[n++] = 0.5 * d1 - q2;
    } else if (p > 0) {
        p = std::sqrt(p);
        out[n++] = 0.5 * (d1 + p) + q2;
        out[n++] = 0.5 * (d1 - p) + q2;
    }
    return n;
}

// Coefficients spanning more than 1e12 defeat the closed form. POV-Ray keeps the largest
// magnitude's signed value as the reference (a negative one lets any later coefficient take
// its place); the same test here, so the same rays go to Sturm.
bool difficult(int n, const double* x) {
    double biggest = 0.0;
    for (int i = 0; i <= n; ++i)
        if (std::abs(x[i]) > biggest) biggest = x[i];
    if (biggest == 0.0) return false;
    for (int i = 0; i <= n; ++i)
        if (x[i] != 0.0 && std::abs(biggest / x[i]) > 1e12) return true;
    return false;
}

// A polynomial by ascending powers, for the Sturm sequence.
struct Poly {
    int order = 0;
    std::array<double, kMaxPolyOrder + 1> c{};
    double at(double t) const {
        double v = c[order];
        for (int i = order - 1; i >= 0; --i) v = v * t + c[i];
        return v;
    }
};

class Sturm {
public:
    Sturm(int order, const double* x) {
        // Monic, ascending.
        Poly& p = seq_[0];
        p.order = order;
        for (int i = 0; i <= order; ++i) p.c[order - i] = x[i] / x[0];
        Poly& d = seq_[1];
        d.order = order - 1;
        for (int i = 1; i <= order; ++i) d.c[i - 1] = i * p.c[i] / order; // p' / order (monic)
        count_ = 2;
        // p_{k+1} = -rem(p_{k-1}, p_k), until the remainder is a constant.
        while (seq_[count_ - 1].order > 0 && count_ < kMaxPolyOrder + 2) {
            Poly r = seq_[count_ - 2];
            const Poly& v = seq_[count_ - 1];
            for (int k = r.order - v.order; k >= 0; --k) {
                double f = r.c[v.order + k] / v.c[v.order];
                for (int j = 0; j <= v.order; ++j) r.c[j + k] -= f * v.c[j];
            }
            int ord = v.order - 1;
            while (ord > 0 && std::abs(r.c[ord]) < kSmallEnough) --ord;
            r.order = ord;
            for (int j = 0; j <= ord; ++j) r.c[j] = -r.c[j];
            for (int j = ord + 1; j <= kMaxPolyOrder; ++j) r.c[j] = 0.0;
            if (ord == 0 && r.c[0] == 0.0) break; // a repeated root: the sequence ends early
            seq_[count_++] = r;
        }
    }
    int changes(double t) const {
        int n = 0;
        double last = seq_[0].at(t);
        for (int i = 1; i < count_; ++i) {
            double v = seq_[i].at(t);
            if (last == 0.0 || last * v < 0.0) ++n;
            if (v != 0.0) last = v;
        }
        return n;
    }
    const Poly& p() const { return seq_[0]; }

private:
    std::array<Poly, kMaxPolyOrder + 2> seq_;
    int count_ = 0;
};

// One root in [a, b] (where p changes sign, or the Sturm count drops by one): bisection with
// the Illinois variant of regula falsi to 1e-12 relative.
double refine(const Sturm& s, double a, double b) {
    const Poly& p = s.p();
    double fa = p.at(a), fb = p.at(b);
    if (fa == 0.0) return a;
    if (fb == 0.0) return b;
    if (fa * fb > 0.0) { // an even-multiplicity root: bisect on the Sturm count
        int atA = s.changes(a);
        for (int it = 0; it < 200 && b - a > kRelError * std::max(1.0, std::abs(a)); ++it) {
            double m = 0.5 * (a + b);
            if (s.changes(m) == atA) a = m;
            else b = m;
        }
        return 0.5 * (a + b);
    }
    int side = 0;
    for (int it = 0; it < 200; ++it) {
        double m = (fb * a - fa * b) / (fb - fa);
        if (!(m > a && m < b)) m = 0.5 * (a + b);
        if (it % 4 == 3) m = 0.5 * (a + b); // guarantees the bracket halves now and then
        double fm = p.at(m);
        if (fm == 0.0) return m;
        if ((fm < 0) == (fa < 0)) {
            a = m;
            fa = fm;
            if (side == -1) fb *= 0.5;
            side = -1;
        } else {
            b = m;
            fb = fm;
            if (side == 1) fa *= 0.5;
            side = 1;
        }
        if (b - a <= kRelError * std::max(std::abs(a), std::abs(b)) || b - a < 1e-300) break;
    }
    return 0.5 * (a + b);
}

int isolate(const Sturm& s, double a, double b, int atA, int atB, double* roots, int depth) {
    const int n = atA - atB;
    if (n <= 0) return 0;
    if (n == 1) {
        roots[0] = refine(s, a, b);
        return 1;
    }
    if (depth > kMaxIterations || b - a <= kRelError * std::max(1.0, std::abs(a))) {
        roots[0] = 0.5 * (a + b); // a cluster narrower than the precision: one root
        return 1;
    }
    double m = 0.5 * (a + b);
    int atM = s.changes(m);
    int k = isolate(s, a, m, atA, atM, roots, depth + 1);
    return k + isolate(s, m, b, atM, atB, roots + k, depth + 1);
}

int sturmRoots(int order, const double* x, double* roots) {
    Sturm s(order, x);
    int atMin = s.changes(0.0), atMax = s.changes(kFarthest);
    return isolate(s, 0.0, kFarthest, atMin, atMax, roots, 0);
}

} // namespace

int solvePolynomial(int n, const double* c0, double* roots, bool sturm, double epsilon) {
    int i = 0;
    while (i < n && std::abs(c0[i]) < kSmallEnough) ++i;
    n -= i;
    const double* c = c0 + i;
    switch (n) {
    case 0: return 0;
    case 1:
        if (c[0] == 0.0) return 0;
        roots[0] = -c[1] / c[0];
        return 1;
    case 2: return quadratic(c, roots);
    case 3:
        if (epsilon > 0.0 && c[2] != 0.0 && std::abs(c[3] / c[2]) < epsilon) return quadratic(c, roots);
        return sturm ? sturmRoots(3, c, roots) : cubic(c, roots);
    case 4:
        if (epsilon > 0.0 && c[3] != 0.0 && std::abs(c[4] / c[3]) < epsilon)
            return sturm ? sturmRoots(3, c, roots) : cubic(c, roots);
        if (sturm || difficult(4, c)) return sturmRoots(4, c, roots);
        return quartic(c, roots);
    default: // Sturm sequences only, after the same root elimination
        if (n > kMaxPolyOrder) return 0;
        if (epsilon > 0.0 && c[n - 1] != 0.0 && std::abs(c[n] / c[n - 1]) < epsilon) return sturmRoots(n - 1, c, roots);
        return sturmRoots(n, c, roots);
    }
}

} // namespace pencil::exact
