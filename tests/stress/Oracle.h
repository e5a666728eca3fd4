#pragma once
// The stress suite's oracle: 512-bit MPFR arithmetic (CGAL::Gmpfr) on the very same double
// inputs the code under test gets, and the one-line summary every stress test prints (its
// worst relative error against the oracle and the bound it asserts there).
#include "pencil/tracer/Quadric.h"

#include <CGAL/Gmpfr.h>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace pencil::stress {

constexpr double u = 0x1p-53; // unit roundoff of double
constexpr int kBits = 512;    // oracle precision: its own error (2^-512) is negligible

// Set the default precision once, before any oracle value exists.
inline const bool kPrecisionSet = (CGAL::Gmpfr::set_default_precision(kBits), true);

using M = CGAL::Gmpfr;
inline M m(double x) { return M(x, kBits); }
inline double dbl(const M& x) { return CGAL::to_double(x); }

struct MV {
    M x, y, z;
};
inline MV mv(const Vec3& v) { return {m(v.x()), m(v.y()), m(v.z())}; }
inline M dot(const MV& a, const MV& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline MV operator-(const MV& a, const MV& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline MV operator+(const MV& a, const MV& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline MV operator*(const M& s, const MV& a) { return {s * a.x, s * a.y, s * a.z}; }
inline M msqrt(const M& x) { return CGAL::sqrt(x); }
inline MV normalized(const MV& a) {
    M n = msqrt(dot(a, a));
    return {a.x / n, a.y / n, a.z / n};
}
inline MV matVec(const Eigen::Matrix3d& A, const MV& v) {
    auto row = [&](int i) { return m(A(i, 0)) * v.x + m(A(i, 1)) * v.y + m(A(i, 2)) * v.z; };
    return {row(0), row(1), row(2)};
}
inline double mnorm(const MV& a) { return dbl(msqrt(dot(a, a))); }

// Worst errors seen in one test case, printed as a one-line summary at its end: the worst
// relative error with the bound asserted for that value (relative too), and the worst ratio
// error/bound over all values.
struct Worst {
    std::string name;
    double rel = 0, relBound = 0, ratio = 0;
    long compared = 0, decided = 0, banded = 0;
    void add(double err, double exact, double bound) {
        ++compared;
        double scale = std::abs(exact);
        if (scale > 0 && err / scale >= rel) rel = err / scale, relBound = bound / scale;
        if (bound > 0) ratio = std::max(ratio, err / bound);
    }
    ~Worst() {
        std::cout << "[stress] " << name << ": worst relative error " << rel << " (bound there " << relBound
                  << "), worst error/bound " << ratio << " (" << compared << " values compared, " << decided
                  << " decisions checked, " << banded << " inside the stated band)" << std::endl;
    }
};

} // namespace pencil::stress
