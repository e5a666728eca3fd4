// Intersections, inside tests and normals, following POV-Ray 3.7's shape code (spheres.cpp,
// planes.cpp, boxes.cpp, cones.cpp, quadrics.cpp, csg.cpp) so that grazing hits agree.
#include "Primitive.h"

#include "GlyphShape.h"
#include "Polynomial.h"

#include <algorithm>
#include <cmath>

namespace pencil::exact {

namespace {

Vec3 objectPoint(const Transform& t, const Vec3& p) { return t.inverse.block<3, 3>(0, 0) * p + t.inverse.block<3, 1>(0, 3); }
Vec3 objectVector(const Transform& t, const Vec3& v) { return t.inverse.block<3, 3>(0, 0) * v; }
// Normals transform by the inverse transpose.
Vec3 worldNormal(const Transform& t, const Vec3& n) { return (t.inverse.block<3, 3>(0, 0).transpose() * n).normalized(); }

bool insideClips(const Primitive& p, const Vec3& point) {
    for (const Primitive* c : p.clips)
        if (!c->inside(point)) return false;
    return true;
}

// Spheres: geometric form with POV-Ray's tolerances (Sphere::Intersect).
bool sphereRoots(const Vec3& origin, const Vec3& dir, const Vec3& centre, double r2, double& t1, double& t2) {
    Vec3 oc = centre - origin;
    double ocSquared = oc.dot(oc);
    double tClosest = oc.dot(dir);
    if (ocSquared >= r2 && tClosest < kEpsilon) return false;
    double halfChord2 = r2 - ocSquared + tClosest * tClosest;
    if (halfChord2 <= kEpsilon) return false;
    double h = std::sqrt(halfChord2);
    t1 = tClosest - h;
    t2 = tClosest + h;
    return true;
}

void push(const Primitive& p, std::vector<Hit>& out, double depth, const Vec3& point, int part) {
    if (p.clips.empty() || insideClips(p, point)) out.push_back(Hit{depth, point, &p, part});
}

// What Primitive::intersect does for a sphere without clipping or bounding (its test counted),
// and what Primitive::inside answers for one without clipping: inline for the children of an
// intersection or merge, the lenses of CSG scenes.
inline void intersectSphere(const Primitive& p, const Ray& ray, std::vector<Hit>& out, std::uint64_t& tests) {
    ++tests;
    double t1, t2;
    if (!sphereRoots(ray.origin, ray.direction, p.centre, p.radius * p.radius, t1, t2)) return;
    if (t1 > kDepthTolerance && t1 < kMaxDistance) out.push_back(Hit{t1, ray.origin + t1 * ray.direction, &p, 0});
    if (t2 > kDepthTolerance && t2 < kMaxDistance) out.push_back(Hit{t2, ray.origin + t2 * ray.direction, &p, 0});
}

inline bool insideOf(const Primitive& p, const Vec3& point) {
    if (p.kind != PrimitiveKind::Sphere || !p.clips.empty()) return p.inside(point);
    const bool in = (point - p.centre).squaredNorm() < p.radius * p.radius;
    return p.inverted ? !in : in;
}

enum BoxSide { kX0 = 1, kX1, kY0, kY1, kZ0, kZ1 };
enum ConePart { kSide = 1, kBase, kCap };

void intersectBox(const Primitive& p, const Ray& ray, std::vector<Hit>& out) {
    Vec3 P = ray.origin, D = ray.direction;
    if (p.transformed) {
        P = objectPoint(p.transform, P);
        D = objectVector(p.transform, D);
    }
    // Slab test in object space with an unnormalised direction, so depths stay world depths.
    double tmin = 0.0, tmax = kBoundHuge;
    int smin = 0, smax = 0;
    for (int axis = 0; axis < 3; ++axis) {
        double lo = p.corner1[axis], hi = p.corner2[axis];
        int sideLo = 1 + 2 * axis, sideHi = 2 + 2 * axis;
        if (D[axis] < -kEpsilon) {
            double t = (lo - P[axis]) / D[axis];
            if (t < tmin) return;
            if (t <= tmax) smax = sideLo, tmax = t;
            t = (hi - P[axis]) / D[axis];
            if (t >= tmin) {
                if (t > tmax) return;
                smin = sideHi, tmin = t;
            }
        } else if (D[axis] > kEpsilon) {
            double t = (hi - P[axis]) / D[axis];
            if (t < tmin) return;
            if (t <= tmax) smax = sideHi, tmax = t;
            t = (lo - P[axis]) / D[axis];
            if (t >= tmin) {
                if (t > tmax) return;
                smin = sideLo, tmin = t;
            }
        } else if (P[axis] < lo || P[axis] > hi) {
            return;
        }
    }
    if (tmax < kDepthTolerance) return;
    auto world = [&](double t) { return Vec3(ray.origin + t * ray.direction); };
    if (tmin > kDepthTolerance) push(p, out, tmin, world(tmin), smin);
    if (tmax < kBoundHuge) push(p, out, tmax, world(tmax), smax);
}

void intersectCone(const Primitive& p, const Ray& ray, std::vector<Hit>& out) {
    // Canonical space: cylinder x^2 + y^2 = 1, 0 <= z <= 1; cone x^2 + y^2 = z^2, dist <= z <= 1.
    Vec3 P = objectPoint(p.transform, ray.origin);
    Vec3 D = objectVector(p.transform, ray.direction);
    double len = D.norm();
    D /= len;
    auto emit = [&](double t, int part) {
        push(p, out, t / len, ray.origin + (t / len) * ray.direction, part);
    };
    const bool cyl = p.kind == PrimitiveKind::Cylinder;
    const double zlo = cyl ? 0.0 : p.coneDist;
    if (cyl) {
        double a = D.x() * D.x() + D.y() * D.y();
        if (a > kEpsilon) {
            double b = P.x() * D.x() + P.y() * D.y();
            double c = P.x() * P.x() + P.y() * P.y() - 1.0;
            double d = b * b - a * c;
            if (d >= 0.0) {
                d = std::sqrt(d);
                double t1 = (-b + d) / a, t2 = (-b - d) / a;
                double z = P.z() + t1 * D.z();
                if (t1 > kConeTolerance && t1 < kMaxDistance && z >= 0.0 && z <= 1.0) emit(t1, kSide);
                z = P.z() + t2 * D.z();
                if (t2 > kConeTolerance && t2 < kMaxDistance && z >= 0.0 && z <= 1.0) emit(t2, kSide);
            }
        }
    } else {
        double a = D.x() * D.x() + D.y() * D.y() - D.z() * D.z();
        double b = D.x() * P.x() + D.y() * P.y() - D.z() * P.z();
        double c = P.x() * P.x() + P.y() * P.y() - P.z() * P.z();
        if (std::abs(a) < kEpsilon) {
            if (std::abs(b) > kEpsilon) {
                double t1 = -0.5 * c / b;
                double z = P.z() + t1 * D.z();
                if (t1 > kConeTolerance && t1 < kMaxDistance && z >= zlo && z <= 1.0) emit(t1, kSide);
            }
        } else {
            double d = b * b - a * c;
            if (d >= 0.0) {
                d = std::sqrt(d);
                double t1 = (-b - d) / a, t2 = (-b + d) / a;
                double z = P.z() + t1 * D.z();
                if (t1 > kConeTolerance && t1 < kMaxDistance && z >= zlo && z <= 1.0) emit(t1, kSide);
                z = P.z() + t2 * D.z();
                if (t2 > kConeTolerance && t2 < kMaxDistance && z >= zlo && z <= 1.0) emit(t2, kSide);
            }
        }
    }
    if (p.closed && std::abs(D.z()) > kEpsilon) {
        double d = (1.0 - P.z()) / D.z();
        double a = P.x() + d * D.x(), b = P.y() + d * D.y();
        if (a * a + b * b <= 1.0 && d > kConeTolerance && d < kMaxDistance) emit(d, kCap);
        d = (zlo - P.z()) / D.z();
        a = P.x() + d * D.x(), b = P.y() + d * D.y();
        if (a * a + b * b <= (cyl ? 1.0 : zlo * zlo) && d > kConeTolerance && d < kMaxDistance) emit(d, kBase);
    }
}

// Torus::Test_Thick_Cylinder: does the ray (object space, unit direction) meet the thick
// cylinder h1 <= y <= h2, r1 <= x^2 + z^2 <= r2 (squared radii) beyond EPSILON?
bool thickCylinder(const Vec3& P, const Vec3& D, double h1, double h2, double r1, double r2) {
    auto within = [&](double k) { return k > kEpsilon && k < kMaxDistance; };
    if (std::abs(D.y()) < kEpsilon) {
        if (P.y() < h1 || P.y() > h2) return false;
    } else {
        for (double h : {h2, h1}) { // the cap plane, then the base plane
            double k = (h - P.y()) / D.y();
            double u = P.x() + k * D.x(), v = P.z() + k * D.z();
            double r = u * u + v * v;
            if (within(k) && r >= r1 && r <= r2) return true;
        }
    }
    double a = D.x() * D.x() + D.z() * D.z();
    if (a <= kEpsilon) return false;
    double b = P.x() * D.x() + P.z() * D.z();
    for (double rr : {r2, r1}) { // the outer wall, then the inner one
        double d = b * b - a * (P.x() * P.x() + P.z() * P.z() - rr);
        if (d < 0.0) continue;
        d = std::sqrt(d);
        for (double k : {(-b + d) / a, (-b - d) / a}) {
            double h = P.y() + k * D.y();
            if (within(k) && h >= h1 && h <= h2) return true;
        }
    }
    return false;
}

// Torus::Intersect and All_Intersections: the quartic of the ray in object space, its origin
// first moved to the bounding sphere (radius R + 2r) for precision; roots to 1e-4 (the root at
// the origin dropped), depths beyond 1e-4.
// Not inlined (nor intersectPoly): their solvers' arrays gave Primitive::intersect a 6.8 KB
// stack frame, probed on every call of every kind (csg_lenses, exact mode: 10 % of the time).
[[gnu::noinline]] void intersectTorus(const Primitive& p, const Ray& ray, std::vector<Hit>& out) {
    constexpr double kTorusTolerance = 1e-4;
    Vec3 P = objectPoint(p.transform, ray.origin);
    Vec3 D = objectVector(p.transform, ray.direction);
    const double len = D.norm();
    D /= len;
    const double R = p.radius, r = p.minorRadius;
    const double inner = R < r ? 0.0 : (R - r) * (R - r), outer = (R + r) * (R + r);
    if (!thickCylinder(P, D, -r, r, inner, outer)) return;
    const double sphere = R + 2.0 * r;
    double closer = 0.0;
    const double dist2 = P.squaredNorm();
    if (dist2 > sphere * sphere) {
        closer = std::sqrt(dist2) - sphere;
        P += closer * D;
    }
    const double R2 = R * R, r2 = r * r;
    const double Py2 = P.y() * P.y(), Dy2 = D.y() * D.y(), PDy2 = P.y() * D.y();
    const double k1 = P.x() * P.x() + P.z() * P.z() + Py2 - R2 - r2;
    const double k2 = P.x() * D.x() + P.z() * D.z() + PDy2;
    const double c[5] = {1.0, 4.0 * k2, 2.0 * (k1 + 2.0 * (k2 * k2 + R2 * Dy2)), 4.0 * (k2 * k1 + 2.0 * R2 * PDy2),
                         k1 * k1 + 4.0 * R2 * (Py2 - r2)};
    double roots[4];
    int n = solvePolynomial(4, c, roots, p.sturm, kTorusTolerance);
    while (n--) {
        const double depth = (roots[n] + closer) / len;
        if (depth > kTorusTolerance && depth < kMaxDistance) push(p, out, depth, ray.origin + depth * ray.direction, 0);
    }
}

// Each term of a poly in POV-Ray's order: powers (i, j, k) of x, y, z, i from the order down,
// then j, then k, each descending.
template <class F> void forEachTerm(int order, F f) {
    int term = 0;
    for (int i = order; i >= 0; --i)
        for (int j = order - i; j >= 0; --j)
            for (int k = order - i - j; k >= 0; --k) f(term++, i, j, k);
}

// Powers 0..order of a point's coordinates.
struct Powers {
    double x[kMaxPolyOrder + 1] = {1}, y[kMaxPolyOrder + 1] = {1}, z[kMaxPolyOrder + 1] = {1};
    Powers(const Vec3& q, int order) {
        for (int n = 1; n <= order; ++n) {
            x[n] = x[n - 1] * q.x();
            y[n] = y[n - 1] * q.y();
            z[n] = z[n - 1] * q.z();
        }
    }
};

double polyValue(const Primitive& p, const Vec3& q) {
    const Powers w(q, p.polyOrder);
    double v = 0;
    forEachTerm(p.polyOrder, [&](int t, int i, int j, int k) {
        if (double c = p.polyCoefficients[t]; c != 0.0) v += c * w.x[i] * w.y[j] * w.z[k];
    });
    return v;
}

Vec3 polyGradient(const Primitive& p, const Vec3& q) {
    const Powers w(q, p.polyOrder);
    Vec3 g = Vec3::Zero();
    forEachTerm(p.polyOrder, [&](int t, int i, int j, int k) {
        const double c = p.polyCoefficients[t];
        if (c == 0.0) return;
        if (i) g.x() += c * i * w.x[i - 1] * w.y[j] * w.z[k];
        if (j) g.y() += c * j * w.x[i] * w.y[j - 1] * w.z[k];
        if (k) g.z() += c * k * w.x[i] * w.y[j] * w.z[k - 1];
    });
    return g;
}

// Poly::intersect: the polynomial along the ray (object space, unit direction) as one in t,
// term by term; its leading zero coefficients dropped (nothing below degree 2 is solved);
// roots to 1e-4 (the one at the origin dropped), depths beyond 1e-4, repeated roots once.
[[gnu::noinline]] void intersectPoly(const Primitive& p, const Ray& ray, std::vector<Hit>& out) {
    constexpr double kPolyTolerance = 1e-4;
    const int order = p.polyOrder;
    Vec3 P = objectPoint(p.transform, ray.origin);
    Vec3 D = objectVector(p.transform, ray.direction);
    const double len = D.norm();
    D /= len;
    // (P_a + t D_a)^n by ascending powers of t, for each axis a and n <= order.
    double pw[3][kMaxPolyOrder + 1][kMaxPolyOrder + 1]; // only the triangle m <= n is read
    for (int a = 0; a < 3; ++a) {
        pw[a][0][0] = 1.0;
        for (int n = 1; n <= order; ++n)
            for (int m = 0; m <= n; ++m) // (P + tD)^n = P (P + tD)^(n-1) + t D (P + tD)^(n-1)
                pw[a][n][m] = P[a] * (m < n ? pw[a][n - 1][m] : 0.0) + D[a] * (m > 0 ? pw[a][n - 1][m - 1] : 0.0);
    }
    double ascending[kMaxPolyOrder + 1] = {};
    forEachTerm(order, [&](int t, int i, int j, int k) {
        const double c = p.polyCoefficients[t];
        if (c == 0.0) return;
        for (int a = 0; a <= i; ++a)
            for (int b = 0; b <= j; ++b)
                for (int e = 0; e <= k; ++e) ascending[a + b + e] += c * pw[0][i][a] * pw[1][j][b] * pw[2][k][e];
    });
    double eqn[kMaxPolyOrder + 1];
    for (int n = 0; n <= order; ++n) eqn[n] = ascending[order - n]; // leading first
    int first = 0, degree = order;
    while (first <= order && eqn[first] == 0.0) ++first, --degree;
    if (degree <= 1) return;
    double roots[kMaxPolyOrder];
    const int n = solvePolynomial(degree, eqn + first, roots, p.sturm, kPolyTolerance);
    for (int i = 0; i < n; ++i) {
        if (!(roots[i] > kPolyTolerance)) continue;
        bool repeated = false;
        for (int j = 0; j < i; ++j) repeated = repeated || roots[j] == roots[i];
        if (repeated) continue;
        const double depth = roots[i] / len;
        push(p, out, depth, ray.origin + depth * ray.direction, 0);
    }
}

} // namespace

void Primitive::intersect(const Ray& ray, std::vector<Hit>& out, std::uint64_t& tests) const {
    // POV-Ray's bounding hierarchy tests a top-level object only for rays that meet its box,
    // which bounded_by narrows to the bounding objects' box.
    if (boxBounded) {
        const Vec3 inv(1.0 / ray.direction.x(), 1.0 / ray.direction.y(), 1.0 / ray.direction.z());
        if (!bounds.hit(ray.origin, inv, kBoundHuge)) return;
    }
    // Ray_In_Bound: each bounding object must be met somewhere along the ray or hold its origin.
    for (const Primitive* b : boundedBy) {
        const std::size_t mark = out.size();
        b->intersect(ray, out, tests);
        const bool met = out.size() > mark;
        out.resize(mark);
        if (!met && !b->inside(ray.origin)) return;
    }
    ++tests;
    switch (kind) {
    case PrimitiveKind::Sphere: {
        double t1, t2;
        if (!sphereRoots(ray.origin, ray.direction, centre, radius * radius, t1, t2)) return;
        if (t1 > kDepthTolerance && t1 < kMaxDistance) push(*this, out, t1, ray.origin + t1 * ray.direction, 0);
        if (t2 > kDepthTolerance && t2 < kMaxDistance) push(*this, out, t2, ray.origin + t2 * ray.direction, 0);
        return;
    }
    case PrimitiveKind::Ellipsoid: {
        // Object space with a normalised direction; depths divided by the direction's length.
        Vec3 o = objectPoint(transform, ray.origin);
        Vec3 d = objectVector(transform, ray.direction);
        double len = d.norm();
        d /= len;
        double t1, t2;
        if (!sphereRoots(o, d, centre, radius * radius, t1, t2)) return;
        if (t1 > kDepthTolerance && t1 < kMaxDistance) push(*this, out, t1 / len, ray.origin + (t1 / len) * ray.direction, 0);
        if (t2 > kDepthTolerance && t2 < kMaxDistance) push(*this, out, t2 / len, ray.origin + (t2 / len) * ray.direction, 0);
        return;
    }
    case PrimitiveKind::Plane: {
        double nd;
        const double t = planeDepth(*this, ray, nd);
        if (std::abs(nd) < kEpsilon) return;
        if (t >= kDepthTolerance && t <= kMaxDistance) push(*this, out, t, ray.origin + t * ray.direction, 0);
        return;
    }
    case PrimitiveKind::Box: intersectBox(*this, ray, out); return;
    case PrimitiveKind::Torus: intersectTorus(*this, ray, out); return;
    case PrimitiveKind::Poly: intersectPoly(*this, ray, out); return;
    case PrimitiveKind::Glyph: {
        const std::size_t first = out.size();
        intersectGlyph(*this, ray, out);
        if (!clips.empty()) // clipped_by keeps the hits inside every clipping object
            out.erase(std::remove_if(out.begin() + static_cast<long>(first), out.end(),
                                     [&](const Hit& h) { return !insideClips(*this, h.point); }),
                      out.end());
        return;
    }
    case PrimitiveKind::Disc: {
        // Disc::Intersect: z = 0 in disc space with a unit direction, depth beyond 1e-6.
        Vec3 P = objectPoint(transform, ray.origin), D = objectVector(transform, ray.direction);
        const double len = D.norm();
        D /= len;
        if (std::abs(D.z()) <= kEpsilon) return;
        const double t = -P.z() / D.z();
        if (t < 0.0) return;
        const double u = P.x() + t * D.x(), v = P.y() + t * D.y(), r2 = u * u + v * v;
        if (r2 < hole2 || r2 > outer2) return;
        const double depth = t / len;
        if (depth > kDepthTolerance && depth < kMaxDistance) push(*this, out, depth, ray.origin + depth * ray.direction, 0);
        return;
    }
    case PrimitiveKind::Cone:
    case PrimitiveKind::Cylinder: intersectCone(*this, ray, out); return;
    case PrimitiveKind::Quadric: {
        // Quadrics::Intersect: a = d^T A d, b = d^T (A o + b), c = F(o), half-b form.
        const Vec3& o = ray.origin;
        const Vec3& d = ray.direction;
        Vec3 Ad = quadric.A * d;
        double a = d.dot(Ad);
        double b = o.dot(Ad) + quadric.b.dot(d);
        double c = quadric.value(o);
        if (a == 0.0) {
            if (b == 0.0) return;
            double t = -0.5 * c / b;
            if (t > kDepthTolerance && t < kMaxDistance) push(*this, out, t, o + t * d, 0);
            return;
        }
        double disc = b * b - a * c;
        if (disc <= 0.0) return;
        disc = std::sqrt(disc);
        // POV-Ray computes (-b +- sqrt(disc)) / a, which cancels for the near root when |ac| << b^2
        // (a ray almost along a paraboloid's axis or a cone's generator loses the surface: its
        // issue 128). The stable pair q / a and c / q gives the same roots without cancellation.
        double q = -(b + std::copysign(disc, b));
        double t1 = q / a, t2 = c / q;
        if (t1 > kDepthTolerance && t1 < kMaxDistance) push(*this, out, t1, o + t1 * d, 0);
        if (t2 > kDepthTolerance && t2 < kMaxDistance) push(*this, out, t2, o + t2 * d, 0);
        return;
    }
    case PrimitiveKind::Union: {
        std::size_t first = out.size();
        for (const Primitive* c : children) c->intersect(ray, out, tests);
        if (!clips.empty()) {
            std::size_t w = first;
            for (std::size_t i = first; i < out.size(); ++i)
                if (insideClips(*this, out[i].point)) out[w++] = out[i];
            out.resize(w);
        }
        return;
    }
    case PrimitiveKind::Merge:
    case PrimitiveKind::Intersection: {
        // Keep a child's hit if it lies inside every other child (intersection) or outside all
        // of them (merge: inner surfaces vanish).
        for (const Primitive* c : children) {
            std::size_t begin = out.size();
            if (c->kind == PrimitiveKind::Sphere && c->unrestricted()) {
                intersectSphere(*c, ray, out, tests); // inline: a call per child was a fifth of the CSG time
            } else {
                c->intersect(ray, out, tests);
            }
            std::size_t w = begin;
            for (std::size_t i = begin; i < out.size(); ++i) {
                bool keep = true;
                for (const Primitive* other : children) {
                    if (other == c) continue;
                    bool in = insideOf(*other, out[i].point);
                    if (kind == PrimitiveKind::Intersection ? !in : in) {
                        keep = false;
                        break;
                    }
                }
                if (keep && !clips.empty()) keep = insideClips(*this, out[i].point);
                if (keep) out[w++] = out[i];
            }
            out.resize(w);
        }
        return;
    }
    }
}

bool Primitive::inside(const Vec3& point) const {
    bool in = false;
    switch (kind) {
    case PrimitiveKind::Sphere: in = (point - centre).squaredNorm() < radius * radius; break;
    case PrimitiveKind::Ellipsoid: in = (objectPoint(transform, point) - centre).squaredNorm() < radius * radius; break;
    case PrimitiveKind::Plane: in = normal.dot(point) + planeD < kEpsilon; break;
    case PrimitiveKind::Box: {
        Vec3 q = transformed ? objectPoint(transform, point) : point;
        in = !(q.x() < corner1.x() || q.x() > corner2.x() || q.y() < corner1.y() || q.y() > corner2.y() ||
               q.z() < corner1.z() || q.z() > corner2.z());
        break;
    }
    case PrimitiveKind::Glyph: in = insideGlyph(*this, point); break;
    case PrimitiveKind::Cylinder:
    case PrimitiveKind::Cone: {
        Vec3 q = objectPoint(transform, point);
        double offset = closed ? -kEpsilon : kEpsilon;
        double w2 = q.x() * q.x() + q.y() * q.y();
        if (kind == PrimitiveKind::Cylinder)
            in = !(w2 > 1.0 + offset || q.z() < 0.0 - offset || q.z() > 1.0 + offset);
        else
            in = !(w2 > q.z() * q.z() + offset || q.z() < coneDist - offset || q.z() > 1.0 + offset);
        break;
    }
    case PrimitiveKind::Quadric: in = quadric.value(point) < kEpsilon; break;
    case PrimitiveKind::Disc: in = objectPoint(transform, point).z() < 0.0; break; // below its plane
    case PrimitiveKind::Poly: in = polyValue(*this, objectPoint(transform, point)) < 1e-4; break;
    case PrimitiveKind::Torus: {
        Vec3 q = objectPoint(transform, point);
        double w = std::sqrt(q.x() * q.x() + q.z() * q.z()) - radius;
        in = q.y() * q.y() + w * w <= minorRadius * minorRadius;
        break;
    }
    case PrimitiveKind::Union:
    case PrimitiveKind::Merge:
        for (const Primitive* c : children)
            if (c->inside(point)) {
                in = true;
                break;
            }
        break;
    case PrimitiveKind::Intersection:
        in = true;
        for (const Primitive* c : children)
            if (!c->inside(point)) {
                in = false;
                break;
            }
        break;
    }
    // Children of CSG carry their own inversion; a primitive's flag flips its inside.
    bool csg = kind == PrimitiveKind::Union || kind == PrimitiveKind::Merge || kind == PrimitiveKind::Intersection;
    if (!csg && inverted) in = !in;
    if (in && !clips.empty()) in = insideClips(*this, point);
    return in;
}

Vec3 Primitive::normalAt(const Hit& hit) const {
    switch (kind) {
    case PrimitiveKind::Sphere: return (hit.point - centre) / radius;
    case PrimitiveKind::Ellipsoid: return worldNormal(transform, objectPoint(transform, hit.point) - centre);
    case PrimitiveKind::Plane: return normal;
    case PrimitiveKind::Box: {
        Vec3 n = Vec3::Zero();
        int axis = (hit.part - 1) / 2;
        n[axis] = (hit.part % 2 == 1) ? -1.0 : 1.0;
        return transformed ? worldNormal(transform, n) : n;
    }
    case PrimitiveKind::Cylinder:
    case PrimitiveKind::Cone: {
        Vec3 q = objectPoint(transform, hit.point);
        if (hit.part == kSide) q.z() = kind == PrimitiveKind::Cylinder ? 0.0 : -q.z();
        else q = Vec3(0, 0, hit.part == kBase ? -1.0 : 1.0);
        return worldNormal(transform, q);
    }
    case PrimitiveKind::Quadric: return quadric.gradient(hit.point).normalized();
    case PrimitiveKind::Disc: return worldNormal(transform, Vec3::UnitZ());
    case PrimitiveKind::Poly: return worldNormal(transform, polyGradient(*this, objectPoint(transform, hit.point)));
    case PrimitiveKind::Glyph: return glyphNormal(*this, hit);
    case PrimitiveKind::Torus: { // from the nearest point of the major circle
        Vec3 q = objectPoint(transform, hit.point);
        double w = std::sqrt(q.x() * q.x() + q.z() * q.z());
        Vec3 m = w > kEpsilon ? Vec3(radius * q.x() / w, 0.0, radius * q.z() / w) : Vec3::Zero();
        return worldNormal(transform, q - m);
    }
    default: return Vec3::UnitY();
    }
}

} // namespace pencil::exact
