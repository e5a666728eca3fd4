// System matrices against exact ray tracing: finite differences of neighbouring rays traced
// with Snell's law must reproduce the product of transfer, refraction and reflection matrices;
// Coddington's equations and exactly traced foci check the curvature terms.
#include "SystemMatrix.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using namespace pencil;
using namespace pencil::pencils;

namespace {

struct Surface {
    Quadric q;
    double kAfter;
    bool reflect;
};

struct ExactRay {
    Vec3 origin, direction;
    double k;
};

// Intersection of a ray with a quadric: the root nearest to `near` (the axial ray's hit), so
// that neighbouring rays stay on the same sheet.
Vec3 hitQuadric(const Quadric& q, const Vec3& o, const Vec3& d, const Vec3* near) {
    double a = d.dot(q.A * d), b = o.dot(q.A * d) + q.b.dot(d), c = q.value(o);
    std::vector<double> roots;
    if (std::abs(a) < 1e-14) roots.push_back(-0.5 * c / b);
    else {
        double disc = b * b - a * c;
        REQUIRE(disc >= 0);
        roots.push_back((-b - std::sqrt(disc)) / a);
        roots.push_back((-b + std::sqrt(disc)) / a);
    }
    double best = 0;
    double bestScore = 1e300;
    for (double t : roots) {
        if (t <= 1e-9) continue;
        double score = near ? (o + t * d - *near).norm() : t;
        if (score < bestScore) bestScore = score, best = t;
    }
    REQUIRE(bestScore < 1e299);
    return o + best * d;
}

// Snell's law (or the mirror) at a quadric, with the normal oriented along the ray.
ExactRay bend(const Surface& s, const Vec3& p, const ExactRay& in) {
    Vec3 n = s.q.gradient(p).normalized();
    if (n.dot(in.direction) < 0) n = -n;
    double c = in.direction.dot(n);
    if (s.reflect) return ExactRay{p, in.direction - 2 * c * n, in.k};
    double eta = in.k / s.kAfter;
    double c2 = 1 - eta * eta * (1 - c * c);
    REQUIRE(c2 >= 0);
    return ExactRay{p, (eta * in.direction + (std::sqrt(c2) - eta * c) * n).normalized(), s.kAfter};
}

struct Setup {
    ReferencePlane start;
    std::vector<Surface> surfaces;
    double finalDistance;
};

// psi at the final reference plane for the paraxial ray psi0 at the start plane.
Vec4 traceExact(const Setup& st, const std::vector<Vec3>& axialHits, const ReferencePlane& final, const Vec4& psi0) {
    const ReferencePlane& p0 = st.start;
    Vec2 s(psi0[2], psi0[3]);
    double k = p0.k;
    Vec3 dir = (s[0] * p0.e1 + s[1] * p0.e2 + std::sqrt(k * k - s.squaredNorm()) * p0.direction) / k;
    ExactRay ray{p0.point + psi0[0] * p0.e1 + psi0[1] * p0.e2, dir.normalized(), k};
    for (std::size_t i = 0; i < st.surfaces.size(); ++i) {
        Vec3 p = hitQuadric(st.surfaces[i].q, ray.origin, ray.direction, &axialHits[i]);
        ray = bend(st.surfaces[i], p, ray);
    }
    double t = (final.point - ray.origin).dot(final.direction) / ray.direction.dot(final.direction);
    Vec3 p = ray.origin + t * ray.direction;
    Vec4 psi;
    psi << (p - final.point).dot(final.e1), (p - final.point).dot(final.e2), ray.k * ray.direction.dot(final.e1),
        ray.k * ray.direction.dot(final.e2);
    return psi;
}

// The product of system matrices along the axial ray, and the final plane.
SystemMatrix systemOf(const Setup& st, std::vector<Vec3>& hits, ReferencePlane& final, SystemMatrix* upToLastSurface = nullptr) {
    SystemMatrix t = SystemMatrix::Identity();
    ReferencePlane plane = st.start;
    for (const Surface& s : st.surfaces) {
        Vec3 p = hitQuadric(s.q, plane.point, plane.direction, nullptr);
        hits.push_back(p);
        Interface i = makeInterface(s.q, p, plane.direction, plane.k, s.kAfter, s.reflect);
        double z = (p - plane.point).norm();
        t = interfaceMatrix(i) * basisChange(plane, i.e1, i.e2) * transferMatrix(z, plane.k) * t;
        plane = ReferencePlane{p, i.outgoing, i.e1Out, i.e2, i.kOut};
    }
    if (upToLastSurface) *upToLastSurface = t;
    t = transferMatrix(st.finalDistance, plane.k) * t;
    final = ReferencePlane{plane.point + st.finalDistance * plane.direction, plane.direction, plane.e1, plane.e2, plane.k};
    return t;
}

ReferencePlane startPlane(const Vec3& point, const Vec3& direction, double k) {
    Vec3 d = direction.normalized();
    Vec3 e1 = d.cross(Vec3(0.3, 1, 0.1)).normalized();
    return ReferencePlane{point, d, e1, d.cross(e1), k};
}

void checkAgainstFiniteDifferences(const Setup& st) {
    std::vector<Vec3> hits;
    ReferencePlane final;
    SystemMatrix t = systemOf(st, hits, final);
    SystemMatrix j;
    const double eps = 1e-5;
    for (int c = 0; c < 4; ++c) {
        Vec4 d = Vec4::Zero();
        d[c] = eps;
        j.col(c) = (traceExact(st, hits, final, d) - traceExact(st, hits, final, -d)) / (2 * eps);
    }
    double scale = t.cwiseAbs().maxCoeff();
    INFO("system matrix\n" << t << "\nfinite differences\n" << j);
    CHECK((j - t).cwiseAbs().maxCoeff() / scale < 1e-8);
    // The residual of the linear model is second order: halving the offset quarters it.
    Vec4 psi(0.02, -0.01, 0.015, 0.01);
    Vec4 r1 = traceExact(st, hits, final, psi) - t * psi;
    Vec4 r2 = traceExact(st, hits, final, psi / 2) - t * (psi / 2);
    double ratio = r1.norm() / r2.norm();
    CHECK(ratio > 3.5);
    CHECK(ratio < 4.5);
}

Quadric sphere(const Vec3& c, double r) { return Quadric::sphere(c, r); }

} // namespace

TEST_CASE("system matrices: entering and leaving a refracting sphere", "[pencil][system]") {
    Setup st{startPlane(Vec3(0.4, 0.3, 0), Vec3(0.05, 0.02, 1), 1.0),
             {{sphere(Vec3(0, 0, 10), 3), 1.5, false}, {sphere(Vec3(0, 0, 10), 3), 1.0, false}},
             7.0};
    checkAgainstFiniteDifferences(st);
}

TEST_CASE("system matrices: a convex mirror", "[pencil][system]") {
    Setup st{startPlane(Vec3(0.5, -0.2, 0), Vec3(0, 0, 1), 1.0), {{sphere(Vec3(0, 0, 10), 2), 1.0, true}}, 6.0};
    checkAgainstFiniteDifferences(st);
}

TEST_CASE("system matrices: a tilted ellipsoid with linear terms", "[pencil][system]") {
    double k[10] = {1, 2, 0.5, 0.3, -0.2, 0.1, 0.4, -0.3, 0.2, -9};
    Transform t = Transform::rotation(Vec3(20, 35, -10)).then(Transform::translation(Vec3(0.2, -0.1, 12)));
    Quadric q = Quadric::fromPovCoefficients(k).transformed(t);
    Setup st{startPlane(Vec3(0.1, 0.2, 0), Vec3(0.03, -0.02, 1), 1.0), {{q, 1.33, false}}, 4.0};
    checkAgainstFiniteDifferences(st);
}

TEST_CASE("system matrices: a saddle", "[pencil][system]") {
    // z = 10 + 0.2 (x^2 - y^2): x^2 - y^2 - 5 z + 50 = 0 scaled.
    double k[10] = {0.2, -0.2, 0, 0, 0, 0, 0, 0, -1, 10};
    Quadric q = Quadric::fromPovCoefficients(k);
    Setup st{startPlane(Vec3(0.3, 0.4, 0), Vec3(0.04, 0.06, 1), 1.0), {{q, 1.4, false}}, 5.0};
    checkAgainstFiniteDifferences(st);
    Setup mirror{startPlane(Vec3(0.3, 0.4, 0), Vec3(0.04, 0.06, 1), 1.0), {{q, 1.0, true}}, 5.0};
    checkAgainstFiniteDifferences(mirror);
}

TEST_CASE("curvature matrix of a sphere is -I/R entering and +I/R leaving", "[pencil][curvature]") {
    Quadric s = sphere(Vec3(0, 0, 5), 2);
    Interface in = makeInterface(s, Vec3(0, 0, 3), Vec3(0, 0, 1), 1.0, 1.5, false);
    CHECK(in.Q.isApprox(-Mat2::Identity() / 2, 1e-12));
    Interface out = makeInterface(s, Vec3(0, 0, 7), Vec3(0, 0, 1), 1.5, 1.0, false);
    CHECK(out.Q.isApprox(Mat2::Identity() / 2, 1e-12));
    // A cylinder along y: curvature 1/R across the axis, 0 along it (principal directions).
    double k[10] = {1, 0, 1, 0, 0, 0, 0, 0, 0, -4};
    Quadric cyl = Quadric::fromPovCoefficients(k);
    Interface c = makeInterface(cyl, Vec3(0, 0, -2), Vec3(0, 0, 1), 1.0, 1.5, false);
    Eigen::SelfAdjointEigenSolver<Mat2> es(c.Q);
    CHECK(es.eigenvalues()[0] == Approx(-0.5));
    CHECK(es.eigenvalues()[1] == Approx(0.0).margin(1e-12));
}

TEST_CASE("Coddington's equations for an oblique refraction at a sphere", "[pencil][coddington]") {
    const double R = 4, n = 1.0, n2 = 1.5, s = 20; // object 20 units before the surface
    Quadric sph = sphere(Vec3(0, 0, 0), R);
    for (double deg : {0.0, 10.0, 25.0, 40.0}) {
        double th = deg * M_PI / 180;
        Vec3 p = R * Vec3(std::sin(th), 0, -std::cos(th)); // incidence angle th for a ray along +z
        Vec3 d = Vec3::UnitZ();
        Interface i = makeInterface(sph, p, d, n, n2, false);
        double ct = i.cosIn, ct2 = i.cosOut;
        CHECK(ct == Approx(std::cos(th)));
        // Pencil from a point source at distance s: T = interface * transfer(s).
        SystemMatrix t = interfaceMatrix(i) * transferMatrix(s, n);
        Vec2 foci = focalDistances(t, n2);
        // Coddington (object distance s, image distances s', t'):
        //   sagittal   n2/s' = (n2 cos' - n cos)/R - n/s ... for a real object before the surface
        //   tangential n2 cos'^2/t' = (n2 cos' - n cos)/R - n cos^2/s
        double power = (n2 * ct2 - n * ct) / R;
        double sag = n2 / (power - n / s);
        double tan = n2 * ct2 * ct2 / (power - n * ct * ct / s);
        Vec2 want(std::min(sag, tan), std::max(sag, tan));
        INFO("incidence " << deg << " degrees");
        CHECK(foci[0] == Approx(want[0]).epsilon(1e-10));
        CHECK(foci[1] == Approx(want[1]).epsilon(1e-10));
    }
}

TEST_CASE("predicted astigmatic foci match exactly traced rays", "[pencil][focus]") {
    // A point source 30 units before a glass ball (n = 1.5, R = 3), the pencil 10 degrees off axis.
    Vec3 centre(0, 0, 0);
    Vec3 source(0, 0, -30);
    double th = 10 * M_PI / 180;
    Vec3 dir(std::sin(th) * 0.08, 0, 1); // aim so the axial ray crosses the ball off-centre
    Setup st{startPlane(source, dir, 1.0), {{sphere(centre, 3), 1.5, false}, {sphere(centre, 3), 1.0, false}}, 0.0};
    std::vector<Vec3> hits;
    ReferencePlane exit;
    SystemMatrix upToExit;
    systemOf(st, hits, exit, &upToExit);
    Vec2 foci = focalDistances(upToExit, 1.0);
    // Exact rays from the source with small angular offsets along each principal direction of
    // B + z D: find where each crosses the axial ray's neighbourhood (the focal line).
    Mat2 B = upToExit.block<2, 2>(0, 2), D = upToExit.block<2, 2>(2, 2);
    Eigen::EigenSolver<Mat2> es(D.inverse() * B);
    for (int j = 0; j < 2; ++j) {
        Vec2 v = es.eigenvectors().col(j).real().normalized();
        Vec4 psi0;
        psi0 << 0, 0, 1e-6 * v[0], 1e-6 * v[1];
        // The offset of the exact ray in the exit plane and its slope give the crossing distance.
        Vec4 at0 = traceExact(st, hits, exit, psi0);
        ReferencePlane later = exit;
        later.point = exit.point + 1.0 * exit.direction;
        Vec4 at1 = traceExact(st, hits, later, psi0);
        Vec2 x0(at0[0], at0[1]), x1(at1[0], at1[1]);
        // With D^-1 B v = lambda v the offset is x(z) = (lambda + z) D v: it shrinks along D v
        // linearly to zero at the focus.
        Vec2 u = (D * v).normalized();
        double a0 = x0.dot(u), a1 = x1.dot(u);
        REQUIRE(std::abs(a0) > 1e-9);
        double z = a0 / (a0 - a1);
        INFO("focus " << j << ": predicted " << foci << ", exact crossing " << z);
        CHECK(z > 1.0);
        CHECK(z < 100.0);
        CHECK(std::min(std::abs(z - foci[0]), std::abs(z - foci[1])) < 1e-4 * std::abs(z));
    }
}
