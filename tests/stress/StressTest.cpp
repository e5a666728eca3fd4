// Numerical stress suite: pencil's double-precision intersections and refraction against an
// oracle in 512-bit MPFR arithmetic (CGAL::Gmpfr) that starts from the very same double inputs,
// plus tiny renders with extreme values that must stay finite.
//
// Every bound below is a first-order forward error bound of the double computation, written
// with u = 2^-53 and the exact (oracle) values of the intermediate quantities, so that the
// ill-conditioning of the problem (grazing rays: 1/h; roots near a double root: 1/sqrt(disc))
// appears explicitly. A safety factor of 2 covers the dropped second-order terms. Each test
// prints the worst relative error and the worst ratio error/bound it saw.
#include "Primitive.h"
#include "SystemMatrix.h"

#include "Oracle.h"
#include "TestScene.h"
#include "pencil/tracer/Render.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <string>

using namespace pencil;
using namespace pencil::exact;
using namespace pencil::stress;

namespace {
// The exact root a computed depth stands for: the one nearest to it.
double nearestRoot(const std::vector<double>& roots, double depth) {
    double best = roots[0];
    for (double t : roots)
        if (std::abs(t - depth) < std::abs(best - depth)) best = t;
    return best;
}
} // namespace

namespace {

std::vector<Hit> hitsOf(const Primitive& p, const Ray& ray) {
    std::vector<Hit> hits;
    std::uint64_t tests = 0;
    p.intersect(ray, hits, tests);
    return hits;
}

// ---------------------------------------------------------------------------------------------
// Spheres and ellipsoids. The oracle solves a t^2 - 2 bh t + cc = 0 for the world depth t
// (object space: o' + t d' with |o'|^2 = r^2 on the surface), exactly from the double inputs.
//
// Pencil (POV-Ray's geometric form) works in object space with a unit direction D:
//   tc = oc.D, hc2 = r^2 - |oc|^2 + tc^2, t = tc -+ sqrt(hc2).
// With absolute errors dO of oc (and a relative error dD of D), first order:
//   |d tc|  <= 4u|oc| + dO + dD|oc|
//   |d hc2| <= e := 10u(|oc|^2 + tc^2 + r^2) + 2(|oc| + |tc|)(dO + dD|oc|)   (cancellation!)
//   |d h|   <= min(e / sqrt(hc2), sqrt(e))        (|sqrt x - sqrt y| <= sqrt|x - y| too)
//   |d t_obj| <= |d tc| + |d h| + 3u|t_obj|,  world: |d t| <= |d t_obj| / len + 4u|t|.
// The 1/sqrt(hc2) = 1/h factor is the conditioning of a grazing hit (h = r sin(angle)).
// ---------------------------------------------------------------------------------------------
struct SphereOracle {
    M a, bh, cc; // world-depth quadratic
    double r = 1, dO = 0, dD = 0;
};

void checkSphereLike(const Primitive& p, const Ray& ray, const SphereOracle& s, Worst& w) {
    std::vector<Hit> hits = hitsOf(p, ray);
    M disc = s.bh * s.bh - s.a * s.cc;
    double len = dbl(msqrt(s.a));                 // world -> object depth factor
    double hc2 = dbl(disc / s.a);                 // object-space squared half chord
    double tcO = dbl(s.bh / msqrt(s.a));          // object-space closest approach
    double ocO = std::sqrt(std::max(0.0, dbl(s.cc)) + s.r * s.r);
    double r2 = s.r * s.r;
    double dPert = s.dO + s.dD * ocO;
    double e = 10 * u * (ocO * ocO + tcO * tcO + r2) + 2 * (ocO + std::abs(tcO)) * dPert;
    double dtc = 4 * u * ocO + dPert;
    double dh = hc2 > 0 ? std::min(e / std::sqrt(hc2), std::sqrt(e)) : std::sqrt(e);

    std::vector<double> roots;
    if (disc >= 0) {
        M sq = msqrt(disc);
        roots = {dbl((s.bh - sq) / s.a), dbl((s.bh + sq) / s.a)};
    }
    auto bound = [&](double t) { return 2 * ((dtc + dh + 3 * u * std::abs(t * len)) / len + 4 * u * std::abs(t)); };

    // Every reported hit is one of the exact roots, within the bound.
    for (const Hit& h : hits) {
        REQUIRE(std::isfinite(h.depth));
        if (roots.empty()) {
            // No real root: a hit is allowed only inside the hc2 band, at the closest approach.
            double tc = dbl(s.bh / s.a), err = std::abs(h.depth - tc), b = bound(tc);
            INFO("hit without a real root: depth " << h.depth << " tc " << tc << " hc2 " << hc2 << " band " << e);
            CHECK(hc2 > kEpsilon - e);
            CHECK(err <= b);
            w.add(err, tc, b);
            continue;
        }
        double best = nearestRoot(roots, h.depth);
        double err = std::abs(h.depth - best), b = bound(best);
        w.add(err, best, b);
        INFO("depth " << h.depth << " exact " << best << " err " << err << " bound " << b << " hc2 " << hc2);
        CHECK(err <= b);
    }

    // The number of hits follows POV-Ray's rules applied to the exact values, except where a
    // rule's quantity lies within its error band of the threshold.
    int lo = 0, hi = 0;
    double ocMinusR = ocO * ocO - r2, band1 = e;
    bool earlyCertain = ocMinusR >= band1 && tcO < kEpsilon - dtc;
    bool earlyPossible = ocMinusR >= -band1 && tcO < kEpsilon + dtc;
    if (!earlyCertain) {
        if (hc2 > kEpsilon + e) {
            for (double t : roots) {
                double to = t * len, b = bound(t) * len;
                bool in = to > kDepthTolerance + b && to < kMaxDistance - b;
                bool maybe = to > kDepthTolerance - b && to < kMaxDistance + b;
                lo += in, hi += maybe;
            }
        } else if (hc2 > kEpsilon - e) {
            hi = 2;
        }
        if (earlyPossible) lo = 0;
    }
    if (lo == hi) ++w.decided;
    else ++w.banded;
    INFO("hits " << hits.size() << " expected " << lo << ".." << hi << " hc2 " << hc2 << " band " << e);
    CHECK(int(hits.size()) >= lo);
    CHECK(int(hits.size()) <= hi);
}

void checkSphere(const Vec3& c, double r, const Ray& ray, Worst& w) {
    Primitive p;
    p.kind = PrimitiveKind::Sphere;
    p.centre = c;
    p.radius = r;
    MV oc = mv(c) - mv(ray.origin), d = mv(ray.direction);
    SphereOracle s{dot(d, d), dot(oc, d), dot(oc, oc) - m(r) * m(r), r, 0, 0};
    // oc = centre - origin is rounded once per component: dO <= u|oc|; the direction is unit
    // only to ~2u, which the oracle keeps (a = d.d) and pencil ignores: dD = 2u.
    s.dO = u * mnorm(oc);
    s.dD = 2 * u;
    checkSphereLike(p, ray, s, w);
}

// sphere { 0, r scale S translate T }, prepared as pencil prepares it.
void checkEllipsoid(double r, const Vec3& S, const Vec3& T, const Ray& ray, Worst& w) {
    Primitive p;
    p.kind = PrimitiveKind::Ellipsoid;
    p.centre = Vec3::Zero();
    p.radius = r;
    p.transformed = true;
    p.transform = Transform::scaling(S).then(Transform::translation(T));
    MV o = mv(ray.origin) - mv(T), d = mv(ray.direction);
    MV S3 = mv(S);
    MV oo{o.x / S3.x, o.y / S3.y, o.z / S3.z}, dd{d.x / S3.x, d.y / S3.y, d.z / S3.z};
    SphereOracle s{dot(dd, dd), -dot(oo, dd), dot(oo, oo) - m(r) * m(r), r, 0, 0};
    // Object-space origin M^-1 o + m with rounded 1/S and -T/S: per component
    // 3u(|o_i| + |T_i|)/|S_i| (the translation cancels against the origin); direction 4u.
    Vec3 dO = 3 * u * (ray.origin.cwiseAbs() + T.cwiseAbs()).cwiseQuotient(S.cwiseAbs());
    s.dO = dO.norm();
    s.dD = 4 * u;
    checkSphereLike(p, ray, s, w);
}

Vec3 randomUnit(std::mt19937_64& g) {
    std::normal_distribution<double> n;
    Vec3 v(n(g), n(g), n(g));
    return v.normalized();
}

Vec3 perpendicular(const Vec3& d, std::mt19937_64& g) {
    Vec3 v = randomUnit(g);
    return (v - v.dot(d) * d).normalized();
}

// A ray that meets a sphere (centre c, radius r) at `s` = sin(angle to the tangent plane),
// starting `L` before the closest approach.
Ray grazingRay(const Vec3& c, double r, double s, double L, std::mt19937_64& g) {
    Vec3 d = randomUnit(g);
    Vec3 e = perpendicular(d, g);
    double p = s < 1e-4 ? r * (1.0 - 0.5 * s * s) : r * std::sqrt(1.0 - s * s);
    return Ray{c + p * e - L * d, d};
}

} // namespace

TEST_CASE("spheres: grazing rays, double roots, radii 1e-6..1e6, far translations", "[stress][sphere]") {
    Worst w{"spheres grazing/translated/far"};
    std::mt19937_64 g(12345);
    const double radii[] = {1e-6, 3.7e-5, 1e-3, 1.0, 12.5, 1e3, 7.3e4, 1e6};
    const Vec3 shifts[] = {Vec3::Zero(), Vec3(1e6, -1e6, 1e6), Vec3(-3.3e6, 0.25, 1e6)};
    // 1e-9 rad from tangent up to head-on; and near-double roots (closest approach r(1 - 1e-16)).
    const double sines[] = {1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.3, 1.0};
    for (double r : radii)
        for (const Vec3& T : shifts)
            for (double s : sines)
                for (double Lr : {2.0, 10.0, 1e3}) {
                    double L = std::min(Lr * r, 9e6);
                    for (int k = 0; k < 3; ++k) checkSphere(T, r, grazingRay(T, r, s, L, g), w);
                }
    // Camera 1e7 away (just inside kMaxDistance) and beyond it.
    for (double r : {1e-6, 1.0, 1e3, 1e6})
        for (double L : {9.9e6, 1.1e7})
            for (double s : {1e-6, 1e-3, 1.0})
                for (int k = 0; k < 3; ++k) checkSphere(Vec3(0, 0, 0), r, grazingRay(Vec3::Zero(), r, s, L, g), w);
}

TEST_CASE("spheres: rays starting exactly on the surface, both directions", "[stress][sphere]") {
    Worst w{"spheres origin on surface"};
    std::mt19937_64 g(777);
    // Pythagorean offsets scaled by powers of two: the origin lies exactly on the sphere.
    struct Triple {
        double x, y, z, r;
    };
    const Triple triples[] = {{3, 4, 0, 5}, {0, -3, 4, 5}, {2, 3, 6, 7}, {-2, -3, 6, 7}, {1, 4, 8, 9}, {-1, 0, 0, 1}};
    const Vec3 centres[] = {Vec3::Zero(), Vec3(1e6, -1e6, 1e6), Vec3(1048576.0, 0.5, -2097152.0)};
    for (int k = -20; k <= 17; k += 3)
        for (const Vec3& c : centres)
            for (const Triple& t : triples) {
                double sc = std::ldexp(1.0, k), r = t.r * sc;
                Vec3 off = Vec3(t.x, t.y, t.z) * sc, o = c + off;
                MV oc = mv(o) - mv(c);
                REQUIRE(dot(oc, oc) == m(r) * m(r)); // exactly on the surface
                Vec3 n = off.normalized();
                for (int j = 0; j < 4; ++j) {
                    Vec3 tang = perpendicular(n, g);
                    double mix = j == 0 ? 0.0 : std::pow(10.0, -3.0 * j); // head-on, then grazing
                    Vec3 in = (-n + mix * tang).normalized();
                    Vec3 inGrazing = (-mix * n + tang).normalized();
                    for (const Vec3& d : {in, Vec3(-in), inGrazing, Vec3(-inGrazing)}) {
                        checkSphere(c, r, Ray{o, d}, w);
                        // The root at depth 0 must never be reported (it is 0 to within the bound).
                        for (const Hit& h : hitsOf([&] {
                                 Primitive p;
                                 p.centre = c;
                                 p.radius = r;
                                 return p;
                             }(), Ray{o, d}))
                            CHECK(h.depth > kDepthTolerance);
                    }
                }
            }
}

TEST_CASE("ellipsoids: scaled spheres with aspect up to 1e6", "[stress][sphere][ellipsoid]") {
    Worst w{"ellipsoids aspect<=1e6"};
    std::mt19937_64 g(4242);
    const Vec3 scales[] = {Vec3(1, 1, 1e6), Vec3(1e6, 1, 1), Vec3(1e-3, 1e3, 1), Vec3(1e-6, 1, 1), Vec3(2.5, 1e-6, 3e-1),
                           Vec3(1e3, 1e3, 1e-3)};
    const Vec3 shifts[] = {Vec3::Zero(), Vec3(1e6, 1e6, -1e6)};
    for (const Vec3& S : scales)
        for (const Vec3& T : shifts)
            for (double s : {1e-9, 1e-6, 1e-3, 0.1, 1.0})
                for (int k = 0; k < 6; ++k) {
                    // Build the ray in object space (unit sphere), then map it to the world.
                    Ray obj = grazingRay(Vec3::Zero(), 1.0, s, 3.0, g);
                    Vec3 o = obj.origin.cwiseProduct(S) + T, d = obj.direction.cwiseProduct(S).normalized();
                    checkEllipsoid(1.0, S, T, Ray{o, d}, w);
                    // Random rays through the bounding region too.
                    Vec3 o2 = (3.0 * randomUnit(g)).cwiseProduct(S) + T;
                    Vec3 aim = (0.9 * randomUnit(g)).cwiseProduct(S) + T;
                    checkEllipsoid(1.0, S, T, Ray{o2, (aim - o2).normalized()}, w);
                }
}

// ---------------------------------------------------------------------------------------------
// Quadrics: pencil solves a t^2 + 2 b t + c = 0 with a = d.Ad, b = d.(Ao + b), c = F(o) by the
// stable pair q / a, c / q with q = -(b + sign(b) sqrt(b^2 - ac)) (or -c / 2b when a == 0). The bound is the conditioning of a
// root under the rounding of the coefficients, taken componentwise:
//   |da| <= 6u a~, |db| <= 8u b~, |dc| <= 10u c~ with a~ = |d|.|A||d|, b~ = |d|.(|A||o| + |b|),
//   c~ = |o|.|A||o| + 2|b|.|o| + |c|,
//   |dt| <= (|da| t^2 + 2|db||t| + |dc|) / (2 sqrt(b^2 - ac)) + 4u|t|, times 2.
// (|a t + b| = sqrt(disc) at a root.) This is what a backward-stable solver attains; the
// textbook formula (-b +- sqrt(disc)) / a, POV-Ray's, loses the near root where |ac| << b^2.
// ---------------------------------------------------------------------------------------------
namespace {

struct QuadricOutcome {
    int missing = 0; // exact roots well inside (kDepthTolerance, kMaxDistance) pencil did not report
};

QuadricOutcome checkQuadric(const Quadric& q, const Ray& ray, Worst& w) {
    Primitive p;
    p.kind = PrimitiveKind::Quadric;
    p.quadric = q;
    std::vector<Hit> hits = hitsOf(p, ray);
    MV o = mv(ray.origin), d = mv(ray.direction), bv = mv(q.b);
    M a = dot(d, matVec(q.A, d));
    M b = dot(d, matVec(q.A, o) + bv);
    M c = dot(o, matVec(q.A, o)) + m(2) * dot(bv, o) + m(q.c);
    Eigen::Matrix3d Aabs = q.A.cwiseAbs();
    Vec3 oa = ray.origin.cwiseAbs(), da = ray.direction.cwiseAbs(), ba = q.b.cwiseAbs();
    double aT = da.dot(Aabs * da), bT = da.dot(Aabs * oa + ba), cT = oa.dot(Aabs * oa) + 2 * ba.dot(oa) + std::abs(q.c);

    std::vector<double> roots;
    double sqrtDisc = 0;
    if (a == 0) {
        if (b != 0) roots.push_back(dbl(-c / (m(2) * b)));
        sqrtDisc = std::abs(dbl(b));
    } else {
        M disc = b * b - a * c;
        if (disc >= 0) {
            M sq = msqrt(disc);
            sqrtDisc = dbl(sq);
            roots = {dbl((-b - sq) / a), dbl((-b + sq) / a)};
        }
    }
    auto bound = [&](double t) {
        double E = 6 * u * aT * t * t + 16 * u * bT * std::abs(t) + 10 * u * cT;
        return 2 * (E / (2 * sqrtDisc) + 4 * u * std::abs(t));
    };
    for (const Hit& h : hits) {
        REQUIRE(std::isfinite(h.depth));
        if (roots.empty()) {
            // Only possible within the band of a vanishing discriminant.
            double discBand = 16 * u * (bT * bT + aT * cT);
            CHECK(std::abs(dbl(b * b - a * c)) <= discBand);
            continue;
        }
        double best = nearestRoot(roots, h.depth);
        double err = std::abs(h.depth - best), bd = bound(best);
        w.add(err, best, bd);
        INFO("depth " << h.depth << " exact " << best << " err " << err << " bound " << bd << " a " << dbl(a) << " b "
                      << dbl(b) << " c " << dbl(c));
        CHECK(err <= bd);
    }
    QuadricOutcome out;
    for (double t : roots) {
        double bd = bound(t);
        if (!(t > kDepthTolerance + bd && t < kMaxDistance - bd)) {
            ++w.banded;
            continue;
        }
        if (sqrtDisc * sqrtDisc <= 16 * u * (bT * bT + aT * cT)) {
            ++w.banded;
            continue;
        }
        ++w.decided;
        bool found = false;
        for (const Hit& h : hits) found |= std::abs(h.depth - t) <= bd;
        if (!found) ++out.missing;
        INFO("exact root " << t << " not reported; a " << dbl(a) << " b " << dbl(b) << " c " << dbl(c));
        CHECK(found);
    }
    return out;
}

Quadric pov(std::initializer_list<double> k) {
    double c[10];
    std::copy(k.begin(), k.end(), c);
    return Quadric::fromPovCoefficients(c);
}

} // namespace

TEST_CASE("quadrics: a plane written as a quadric, double roots", "[stress][quadric]") {
    Worst w{"quadrics plane/double roots"};
    std::mt19937_64 g(99);
    // z = 5 as a quadric (a == 0 exactly, linear branch), also after a rotation and a far shift.
    Transform rot = Transform::rotation(Vec3(10, 20, 30)).then(Transform::translation(Vec3(1e6, -1e6, 3)));
    for (const Quadric& q : {pov({0, 0, 0, 0, 0, 0, 0, 0, 1, -5}), pov({0, 0, 0, 0, 0, 0, 0, 0, 1, -5}).transformed(rot)})
        for (int k = 0; k < 200; ++k) {
            Vec3 o = 10.0 * randomUnit(g) + (k % 2 ? Vec3(1e6, -1e6, 0) : Vec3::Zero());
            checkQuadric(q, Ray{o, randomUnit(g)}, w);
        }
    // Near-tangent double roots on a quadric sphere of radius 1 translated far.
    for (double T : {0.0, 1e3, 1e6})
        for (double s : {1e-8, 1e-6, 1e-4, 1e-2}) {
            Vec3 c(T, -T, 0.5 * T);
            Quadric q = Quadric::sphere(c, 1.0);
            for (int k = 0; k < 20; ++k) checkQuadric(q, grazingRay(c, 1.0, s, 4.0, g), w);
        }
}

// Random rays through the hyperboloids' walls include |ac| << b^2 (e.g. a = 1.3e-3, b = -2.5,
// c = 2.6), where the textbook formula lost the near root (6e-14 off against a conditioning
// bound of 4.4e-15) before the quadric used the pair q/a, c/q.
TEST_CASE("quadrics: hyperboloids near their cone, cone apex", "[stress][quadric]") {
    Worst w{"quadrics hyperboloid/apex"};
    std::mt19937_64 g(99);
    // x^2 + y^2 - z^2 = eps: hyperboloids of one sheet approaching the cone (eps = 0).
    for (double eps : {1e-2, 1e-6, 1e-9, 1e-12, 1e-15, 0.0})
        for (int k = 0; k < 200; ++k) {
            Quadric q = pov({1, 1, -1, 0, 0, 0, 0, 0, 0, -eps});
            // Rays passing at 1e-12..1 from the apex, from a few units away.
            double miss = std::pow(10.0, -12.0 * std::uniform_real_distribution<double>(0, 1)(g));
            Vec3 d = randomUnit(g);
            Vec3 o = miss * perpendicular(d, g) - 3.0 * d;
            checkQuadric(q, Ray{o, d}, w);
            // And through the cone's wall away from the apex.
            checkQuadric(q, Ray{Vec3(0.1, 0.2, 2.0) + 4.0 * randomUnit(g), randomUnit(g)}, w);
        }
}

// t = (-b + sqrt(b^2 - ac)) / a cancels when |ac| << b^2, i.e. when a = d.Ad is tiny but not
// zero (a paraboloid seen along its axis, a ray parallel to a hyperboloid's or a cone's
// asymptote up to ~1e-8 rad): the near root came out as 0 (dropped) or with a relative error
// ~ u b^2 / (ac). The quadric now uses t = c / (-b - sign(b) sqrt(disc)); no root may be missing.
TEST_CASE("quadrics: near-degenerate a ~ 0 along the ray", "[stress][quadric]") {
    Worst w{"quadrics a~0 along the ray"};
    int missing = 0;
    // Paraboloid x^2 + y^2 - z = 0, rays tilted by phi from its axis, starting below the apex.
    Quadric parab = pov({1, 1, 0, 0, 0, 0, 0, 0, -1, 0});
    // Cone x^2 + y^2 - z^2 = 0 and a nearby hyperboloid, rays tilted by phi from a generator.
    Quadric cone = pov({1, 1, -1, 0, 0, 0, 0, 0, 0, 0});
    Quadric hyp = pov({1, 1, -1, 0, 0, 0, 0, 0, 0, -1e-4});
    for (double phi : {1e-3, 1e-5, 1e-7, 1e-8, 1e-9, 1e-10, 1e-12, 0.0}) {
        for (double x : {0.0, 0.3, -0.7}) {
            Ray r{Vec3(x, 0.1, -1.0), Vec3(std::sin(phi), 0, std::cos(phi))};
            missing += checkQuadric(parab, r, w).missing;
        }
        Vec3 gen = Vec3(1, 0, 1).normalized();
        Vec3 d = (gen + phi * Vec3(0, 1, 0)).normalized();
        for (const Vec3& o : {Vec3(0.5, 0.0, 0.0), Vec3(-0.2, 0.3, 0.1), Vec3(2, 0, 0)}) {
            missing += checkQuadric(cone, Ray{o, d}, w).missing;
            missing += checkQuadric(hyp, Ray{o, d}, w).missing;
        }
    }
    std::cout << "[stress] quadrics a~0: " << missing << " exact roots in range not reported" << std::endl;
}

// ---------------------------------------------------------------------------------------------
// Refraction near the critical angle, through makeInterface on planes (normal exact in the
// oracle: the normalised gradient of pencil's double coefficients).
// Pencil: c2 = 1 - eta^2 (1 - cos^2) with eta = k/k'. cos = d.N has error <= 8u (normalising N,
// the dot product, and |d| = 1 only to 2u), so |d c2| <= band := 16u(1 + eta^2). TIR must be
// decided as the exact sign of c2 whenever |c2| > band; in angle the band is
// band / |dc2/dtheta| = band / (2 sqrt(eta^2 - 1)) ~ 3e-15 rad for eta = 1.5.
// Refracted direction: d' = eta d + (sqrt(c2) - eta cos) N, so
//   |d d'| <= 2 [min(band / (2 sqrt(c2)), sqrt(band)) + 8u(1 + 2 eta)]
// (sqrt is ill-conditioned at c2 -> 0: the refracted ray grazes the surface). Reflection: 16u.
// ---------------------------------------------------------------------------------------------
TEST_CASE("refraction: total internal reflection within 1e-12 of the critical angle", "[stress][refraction]") {
    Worst w{"refraction near critical angle"};
    std::mt19937_64 g(2024);
    const Vec3 normals[] = {Vec3(0, 0, 1), Vec3(1, 2, 2) / 3.0, Vec3(-0.3, 0.7, 0.1)};
    const double offsets[] = {1e-6, 1e-8, 1e-10, 1e-11, 3e-12, 1e-12, 3e-13, 1e-13, 1e-14, 3e-15, 1e-15, 0.0};
    for (const Vec3& n0 : normals)
        for (double k : {1.5, 1.33, 2.417, 1.0000001})
            for (double delta : offsets)
                for (int side : {-1, 1})
                    for (int j = 0; j < 4; ++j) {
                        const double kOut = 1.0;
                        Quadric q = Quadric::plane(n0, 0.25);
                        Vec3 point = n0.normalized() * 0.25;
                        Vec3 nd = q.gradient(point).normalized();
                        Vec3 tv = perpendicular(nd, g);
                        double theta = std::asin(kOut / k) + side * delta;
                        Vec3 d = (std::cos(theta) * nd + std::sin(theta) * tv).normalized();
                        if (j % 2) d = -d; // approach from the other side (N is flipped along the ray)
                        pencils::Interface itf = pencils::makeInterface(q, point, d, k, kOut, false);

                        MV dn = normalized(mv(d));
                        MV gr = m(2) * (matVec(q.A, mv(point)) + mv(q.b));
                        MV nn = normalized(gr);
                        M cosE = dot(dn, nn);
                        if (cosE < 0) {
                            nn = m(-1) * nn;
                            cosE = -cosE;
                        }
                        M eta = m(k) / m(kOut);
                        M c2 = m(1) - eta * eta * (m(1) - cosE * cosE);
                        double c2d = dbl(c2), etad = dbl(eta);
                        double band = 16 * u * (1 + etad * etad);
                        bool tirExact = c2 < 0;
                        if (std::abs(c2d) > band) {
                            ++w.decided;
                            INFO("k " << k << " delta " << side * delta << " exact c2 " << c2d);
                            CHECK(itf.totalInternalReflection == tirExact);
                        } else {
                            ++w.banded;
                        }
                        MV out;
                        double bound;
                        if (itf.totalInternalReflection) {
                            out = dn - (m(2) * dot(dn, nn)) * nn;
                            bound = 16 * u;
                        } else {
                            M c2p = c2 < 0 ? m(0) : c2;
                            out = normalized(eta * dn + (msqrt(c2p) - eta * cosE) * nn);
                            double sq = std::sqrt(std::max(c2d, 0.0));
                            double ds = sq > 0 ? std::min(band / (2 * sq), std::sqrt(band)) : std::sqrt(band);
                            bound = 2 * (ds + 8 * u * (1 + 2 * etad));
                        }
                        MV diff = mv(itf.outgoing) - out;
                        double err = mnorm(diff);
                        w.add(err, 1.0, bound); // unit vectors: absolute = relative error
                        INFO("k " << k << " delta " << side * delta << " c2 " << c2d << " err " << err << " bound "
                                  << bound);
                        CHECK(err <= bound);
                        CHECK(std::isfinite(itf.cosOut));
                    }
}

// ---------------------------------------------------------------------------------------------
// Renders: tiny scenes with extreme values must produce finite pixels only.
// ---------------------------------------------------------------------------------------------
namespace {

struct Rendered {
    Framebuffer fb;
    RenderStats stats;
};

long nonFinite(const Framebuffer& fb, double& maxv) {
    long bad = 0;
    for (float v : fb.rgb) {
        if (!std::isfinite(v)) ++bad;
        else maxv = std::max(maxv, double(std::abs(v)));
    }
    for (float e : fb.error) bad += !std::isfinite(e) || e < 0;
    return bad;
}

// Renders in exact mode and in pencil mode: both finite, and every pencil pixel within its
// predicted bound of the exact one (plus float rounding of the stored values).
Rendered renderFinite(const std::string& name, const std::string& sdl) {
    auto p = test::parseText(sdl);
    RenderOptions o;
    o.width = 48;
    o.height = 36;
    RenderStats stats, pencilStats;
    Framebuffer fb = renderExact(p.scene, o, &stats);
    Framebuffer pf = renderPencil(p.scene, o, &pencilStats);
    REQUIRE(fb.rgb.size() == std::size_t(48 * 36 * 3));
    REQUIRE(pf.rgb.size() == fb.rgb.size());
    double maxv = 0;
    long bad = nonFinite(fb, maxv), badPencil = nonFinite(pf, maxv);
    long outside = 0, bounded = 0;
    double worstRatio = 0;
    Worst w{"render " + name + ": pencil against exact mode (the oracle here)"};
    for (std::size_t i = 0; i < fb.rgb.size(); ++i) {
        double d = std::abs(double(pf.rgb[i]) - double(fb.rgb[i]));
        double rounding = 2e-7 * std::max(1.0, std::abs(double(fb.rgb[i])));
        w.add(d, fb.rgb[i], pf.error[i] + rounding);
        outside += d > pf.error[i] + rounding;
        if (pf.error[i] > rounding) {
            ++bounded;
            worstRatio = std::max(worstRatio, d / pf.error[i]);
        }
    }
    std::cout << "[stress] render " << name << ": " << bad << "/" << badPencil
              << " non-finite values (exact/pencil), max |value| " << maxv << ", rays camera/reflect/refract/shadow "
              << stats.cameraRays << "/" << stats.reflectionRays << "/" << stats.refractionRays << "/"
              << stats.shadowRays << "; pencil: " << pencilStats.pencil.pencils << " proven, "
              << pencilStats.pencil.splits << " splits, " << pencilStats.pencil.exactRays << " rays traced exactly, "
              << pencilStats.pencil.paraxialHits << " from matrices; worst |pencil - exact| / bound " << worstRatio
              << " over " << bounded << " bounded values, " << outside << " outside" << std::endl;
    CHECK(bad == 0);
    CHECK(badPencil == 0);
    CHECK(stats.nonFinitePixels == 0);
    CHECK(pencilStats.nonFinitePixels == 0);
    CHECK(outside == 0);
    return {fb, stats};
}

} // namespace

TEST_CASE("renders: huge and tiny radii", "[stress][render]") {
    renderFinite("huge/tiny radii", R"(
camera { location <0, 0, -10> look_at 0 }
light_source { <100, 100, -100> color rgb 1 }
sphere { <0, 0, 1e6 + 5>, 1e6 pigment { rgb 1 } finish { phong 1 } }
sphere { <0, -1e6 - 2, 0>, 1e6 pigment { rgb <1, 0.5, 0> } finish { reflection 0.5 } }
sphere { 0, 1e-6 pigment { rgb <1, 0, 0> } }
sphere { <0, 0, -9.9999>, 1e-6 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.5 } }
sphere { <1, 1, 0>, 1e-5 scale <1, 1, 1e6> pigment { rgb 1 } }
sphere { <-2, 0, 0>, 1 scale <1e-6, 1, 1> pigment { rgb <0, 1, 0> } }
)");
}

TEST_CASE("renders: everything translated 1e6, camera 1e7 away", "[stress][render]") {
    const std::string scene = R"(
camera { location T + <0, 1, -5> look_at T }
light_source { T + <10, 10, -10> color rgb 1 }
sphere { T, 1 pigment { rgb 1 } finish { phong 1 reflection 0.3 } }
sphere { T + <1.5, 0, 0>, 0.5 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.5 } }
plane { y, -1 translate T pigment { checker rgb 0 rgb 1 } }
quadric { <1, 4, 1>, <0, 0, 0>, <0, 0, 0>, -0.25 translate T + <-2, 0, 0> pigment { rgb 1 } }
)";
    Rendered near = renderFinite("translated 0 (reference)", "#declare T = <0, 0, 0>;\n" + scene);
    Rendered far = renderFinite("translated 1e6", "#declare T = <1e6, -1e6, 1e6>;\n" + scene);
    // The same scene 1e6 away: positions lose ~1e6 u ~ 1e-10, far below every tolerance, so the
    // images agree except where a pixel centre lies on an edge or a checker boundary.
    long differ = 0;
    double maxDiff = 0;
    for (std::size_t i = 0; i < near.fb.rgb.size(); ++i) {
        double dv = std::abs(double(near.fb.rgb[i]) - double(far.fb.rgb[i]));
        maxDiff = std::max(maxDiff, dv);
        differ += dv > 1e-3;
    }
    std::cout << "[stress] render translated 1e6 vs 0: " << differ << " of " << near.fb.rgb.size()
              << " values differ by > 1e-3, max difference " << maxDiff << std::endl;
    renderFinite("camera 9.99e6 away", R"(
camera { location <0, 0, -9.99e6> look_at 0 angle 1e-5 }
light_source { <0, 1e6, -9e6> color rgb 1 }
sphere { 0, 1 pigment { rgb 1 } }
sphere { <0.5, 0, 1>, 0.7 pigment { rgbf <1, 1, 1, 0.8> } interior { ior 1.33 } }
)");
}

TEST_CASE("renders: two facing mirrors at max_trace_level 256", "[stress][render]") {
    renderFinite("mirror corridor", R"(
global_settings { max_trace_level 256 adc_bailout 0 }
camera { location <0, 0, 0> look_at <0.02, 0.01, 1> angle 20 }
light_source { <0, 0, 0.5> color rgb 1 }
plane { z, 1 pigment { rgb 0.5 } finish { reflection 1 ambient 0.01 diffuse 0.1 } }
plane { z, -1 pigment { rgb 0.5 } finish { reflection 1 ambient 0.01 diffuse 0.1 } }
)");
    // A corridor: rays advance ~0.05 per unit of height, bouncing ~200 times before the far wall.
    renderFinite("mirror corridor 200 bounces", R"(
global_settings { max_trace_level 256 adc_bailout 0 }
camera { location <0, 0, 0> look_at <1, 0, 0.05> angle 1 }
light_source { <1, 0, 0> color rgb 1 }
plane { z, 1 finish { reflection 1 ambient 0 diffuse 0 } pigment { rgb 1 } }
plane { z, -1 finish { reflection 1 ambient 0 diffuse 0 } pigment { rgb 1 } }
plane { x, 8000 pigment { rgb <1, 0.8, 0.6> } finish { ambient 1 diffuse 0 } }
)");
}

TEST_CASE("renders: 30 concentric glass spheres", "[stress][render]") {
    renderFinite("30 nested glass spheres", R"(
global_settings { max_trace_level 256 }
camera { location <0, 0, -10> look_at 0 }
light_source { <10, 10, -10> color rgb 1 }
#declare I = 1;
#while (I <= 30)
  sphere { 0, I * 0.1 pigment { rgbf <1, 1, 1, 0.95> } interior { ior 1.1 + 0.01 * I } }
  #declare I = I + 1;
#end
plane { y, -4 pigment { checker rgb 0 rgb 1 } }
)");
}
