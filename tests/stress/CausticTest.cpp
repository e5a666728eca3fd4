// Pencils through foci and near caustics, and nearly singular system matrices.
//
// A pencil refracted by a glass ball or reflected by a concave mirror converges to its two
// astigmatic foci; a target surface is placed so that the transfer segment from the last
// element to it contains its focus, or nearly does (relative distance 1 down to 1e-12, and 0).
// There the position block B of the accumulated system matrix becomes singular. What must hold:
//  - ParaxialSurface::build/predict: every ray it predicts has its exact hit (the double ray
//    against the surface in 512-bit MPFR) within the ray's own pointError, its exact unit normal
//    within normalError, and nothing it returns is NaN or infinite; otherwise it refuses (the
//    ray is then hit exactly by the tracer);
//  - the system-matrix product: within the componentwise rounding bound of a product of 4x4
//    matrices, 2 (n-1) gamma_4 |F_n|...|F_1| (gamma_4 = 4u / (1 - 4u)), however small B is;
//  - focalDistances: within the forward error bound of its cancellation-free quadratic (derived
//    below from the rounding of its coefficients), finite, and with the right number of foci,
//    also for a singular direction block D (a collimated pencil has no focus).
#include "Oracle.h"
#include "ParaxialHit.h"
#include "Primitive.h"
#include "SystemMatrix.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <optional>
#include <vector>

using namespace pencil;
using namespace pencil::exact;
using namespace pencil::pencils;
using namespace pencil::stress;

namespace {

std::optional<Hit> nearestHit(const Primitive& p, const Ray& ray) {
    std::vector<Hit> hits;
    std::uint64_t tests = 0;
    p.intersect(ray, hits, tests);
    std::optional<Hit> best;
    for (const Hit& h : hits)
        if (h.depth > kMinIsectDepth && (!best || h.depth < best->depth)) best = h;
    return best;
}

Vec3 perpendicularTo(const Vec3& d) {
    Vec3 h = std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    return d.cross(h).normalized();
}

// A sphere the pencil crosses before the target: refracting into kAfter, or a mirror.
struct Element {
    Vec3 centre;
    double radius, kAfter;
    bool reflect;
};

Primitive spherePrimitive(const Vec3& c, double r) {
    Primitive p;
    p.kind = PrimitiveKind::Sphere;
    p.centre = c;
    p.radius = r;
    return p;
}

// A ray through the elements in double (Snell or the mirror at each nearest hit).
std::optional<Ray> traceThrough(const std::vector<Element>& elements, Ray ray, double& k) {
    for (const Element& e : elements) {
        auto h = nearestHit(spherePrimitive(e.centre, e.radius), ray);
        if (!h) return std::nullopt;
        Interface i = makeInterface(Quadric::sphere(e.centre, e.radius), h->point, ray.direction, k, e.kAfter, e.reflect);
        if (i.totalInternalReflection && !e.reflect) return std::nullopt;
        ray = Ray{h->point, i.outgoing};
        k = i.kOut;
    }
    return ray;
}

// A point pencil from `eye` along `axis` through the elements: the axial ray's element matrices
// (transfer, basis change, interface for each element, in order of application), the outgoing
// axial ray and the index after the last element.
struct Optics {
    std::vector<SystemMatrix> factors;
    Ray out;
    double kOut = 1;
    SystemMatrix product() const {
        SystemMatrix t = SystemMatrix::Identity();
        for (const SystemMatrix& f : factors) t = f * t;
        return t;
    }
};

Optics opticsOf(const Vec3& eye, const Vec3& axis, const std::vector<Element>& elements) {
    Optics o;
    Vec3 d = axis.normalized(), e1 = perpendicularTo(d);
    ReferencePlane plane{eye, d, e1, d.cross(e1), 1.0};
    for (const Element& e : elements) {
        auto h = nearestHit(spherePrimitive(e.centre, e.radius), Ray{plane.point, plane.direction});
        REQUIRE(h);
        Interface i = makeInterface(Quadric::sphere(e.centre, e.radius), h->point, plane.direction, plane.k, e.kAfter,
                                    e.reflect);
        REQUIRE_FALSE((i.totalInternalReflection && !e.reflect));
        o.factors.push_back(transferMatrix(h->depth, plane.k));
        o.factors.push_back(basisChange(plane, i.e1, i.e2));
        o.factors.push_back(interfaceMatrix(i));
        plane = ReferencePlane{h->point, i.outgoing, i.e1Out, i.e2, i.kOut};
    }
    o.out = Ray{plane.point, plane.direction};
    o.kOut = plane.k;
    return o;
}

struct Setup {
    const char* name;
    Vec3 eye, axis;
    std::vector<Element> elements;
};

// A glass ball seen off axis (astigmatic), nearly on axis (the two foci almost coincide), and a
// concave mirror seen from inside.
std::vector<Setup> focusingSetups() {
    const std::vector<Element> ball{{Vec3::Zero(), 1.0, 1.5, false}, {Vec3::Zero(), 1.0, 1.0, false}};
    return {{"glass ball, off axis", Vec3(0, 0, -10), Vec3(0.3, 0.1, 10), ball},
            {"glass ball, near the axis", Vec3(0, 0, -10), Vec3(0.002, 0.001, 10), ball},
            {"concave mirror", Vec3(0.2, 0.1, -0.5), Vec3(0.1, 0.05, 1), {{Vec3::Zero(), 2.0, 1.0, true}}}};
}

// The target surface and its exact hit: an ellipsoid (a sphere is one with S = (r, r, r)),
// x = S y + T with |y| = 1, or a plane n.x + D = 0, solved in MPFR for the double ray.
struct Target {
    const char* name;
    Primitive p;
    bool plane = false;
    Vec3 S = Vec3::Ones(), T = Vec3::Zero();

    struct Exact {
        double depth;
        MV point, normal; // normal facing the ray, unit
    };
    std::optional<Exact> hit(const Ray& ray) const {
        MV o = mv(ray.origin), d = mv(ray.direction);
        if (plane) {
            MV n = mv(p.normal);
            M nd = dot(n, d);
            if (nd == 0) return std::nullopt;
            M t = -(dot(n, o) + m(p.planeD)) / nd;
            if (!(t > kMinIsectDepth)) return std::nullopt;
            MV nn = normalized(n);
            return Exact{dbl(t), o + t * d, nd > 0 ? m(-1) * nn : nn};
        }
        MV s = mv(S), oo = o - mv(T);
        MV os{oo.x / s.x, oo.y / s.y, oo.z / s.z}, ds{d.x / s.x, d.y / s.y, d.z / s.z};
        M a = dot(ds, ds), bh = -dot(os, ds), cc = dot(os, os) - m(1);
        M disc = bh * bh - a * cc;
        if (disc < 0) return std::nullopt;
        M sq = msqrt(disc);
        for (const M& t : {M((bh - sq) / a), M((bh + sq) / a)}) {
            if (!(t > kMinIsectDepth)) continue;
            MV y = os + t * ds;
            MV n = normalized(MV{y.x / s.x, y.y / s.y, y.z / s.z});
            return Exact{dbl(t), o + t * d, dot(n, d) > 0 ? m(-1) * n : n};
        }
        return std::nullopt;
    }
};

// Targets whose surface the axial ray `a` meets at `at`: a tilted plane, a convex sphere, a
// concave sphere seen from inside, and a tilted-normal ellipsoid of aspect 2.7.
std::vector<Target> targetsAt(const Vec3& at, const Vec3& a) {
    Vec3 side = perpendicularTo(a);
    Vec3 n = (-a + 0.35 * side).normalized(); // outward normal at `at`, 20 degrees off the ray
    std::vector<Target> ts;
    {
        Target t{"tilted plane", {}, true};
        t.p.kind = PrimitiveKind::Plane;
        t.p.normal = n;
        t.p.planeD = -n.dot(at);
        ts.push_back(t);
    }
    for (auto [name, r, sign] : {std::tuple{"convex sphere r 0.3", 0.3, 1.0}, std::tuple{"concave sphere r 2", 2.0, -1.0}}) {
        Vec3 c = at - sign * r * n;
        Target t{name, spherePrimitive(c, r)};
        t.S = Vec3::Constant(r);
        t.T = c;
        ts.push_back(t);
    }
    {
        // Outward normal M^-T y0 = S^-1 y0 along n: y0 = normalize(S n); T = at - S y0.
        Vec3 S(0.4, 0.15, 0.25);
        Vec3 y0 = S.cwiseProduct(n).normalized();
        Target t{"ellipsoid 0.4 x 0.15 x 0.25", {}};
        t.p.kind = PrimitiveKind::Ellipsoid;
        t.p.centre = Vec3::Zero();
        t.p.radius = 1.0;
        t.p.transformed = true;
        t.S = S;
        t.T = at - S.cwiseProduct(y0);
        t.p.transform = Transform::scaling(S).then(Transform::translation(t.T));
        ts.push_back(t);
    }
    return ts;
}

struct Counts {
    long built = 0, buildRefused = 0, predicted = 0, refused = 0;
};

// The sub-pencil rays[0] (axial) .. rays[n-1] on the target, in a medium of index k.
void checkPencil(const Target& target, const std::vector<Ray>& rays, double k, Worst& wp, Worst& wn, Counts& c) {
    auto axialHit = nearestHit(target.p, rays[0]);
    if (!axialHit) return;
    ParaxialSurface model;
    if (!model.build(target.p, rays[0], *axialHit, k)) {
        ++c.buildRefused;
        return;
    }
    ++c.built;
    REQUIRE(model.system().allFinite());
    for (std::size_t i = 1; i < rays.size(); ++i) {
        ParaxialPrediction pr;
        if (!model.predict(rays[i], pr)) {
            ++c.refused;
            continue;
        }
        ++c.predicted;
        REQUIRE(pr.point.allFinite());
        REQUIRE(pr.normal.allFinite());
        REQUIRE(std::isfinite(pr.pointError));
        REQUIRE(std::isfinite(pr.normalError));
        auto ex = target.hit(rays[i]);
        INFO(target.name << ": ray " << i << " predicted " << pr.point.transpose() << " +- " << pr.pointError);
        REQUIRE(ex);
        double dp = mnorm(mv(pr.point) - ex->point), dn = mnorm(mv(pr.normal) - ex->normal);
        wp.add(dp, ex->depth, pr.pointError);
        wn.add(dn, 1.0, pr.normalError);
        INFO("point error " << dp << " bound " << pr.pointError << "; normal error " << dn << " bound " << pr.normalError);
        CHECK(dp <= pr.pointError);
        CHECK(dn <= pr.normalError);
    }
}

// A 4x4 point pencil of angular spacing `step` about `axis` from `eye` (a camera sub-pencil;
// the axial ray first), through the elements.
std::vector<Ray> subPencil(const Setup& s, double step, double& k) {
    Vec3 a = s.axis.normalized(), e1 = perpendicularTo(a), e2 = a.cross(e1);
    std::vector<Ray> rays;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            int order = (i == 1 && j == 1) ? 0 : 1;
            Vec3 d = (a + (i - 1) * step * e1 + (j - 1) * step * e2).normalized();
            k = 1.0;
            auto r = traceThrough(s.elements, Ray{s.eye, d}, k);
            if (!r) continue;
            if (order == 0) rays.insert(rays.begin(), *r);
            else rays.push_back(*r);
        }
    return rays;
}

const double kDeltas[] = {1.0, 0.3, 0.1, 1e-2, 1e-3, 1e-4, 1e-6, 1e-8, 1e-10, 1e-11, 1e-12, 0.0,
                          -1e-12, -1e-10, -1e-8, -1e-6, -1e-4, -1e-2, -0.1, -0.5};

} // namespace

TEST_CASE("caustics: paraxial hits on surfaces at and near a pencil's focus are within their bound or refused",
          "[stress][caustic]") {
    Worst wp{"caustics: paraxial hit point (relative to depth)"}, wn{"caustics: paraxial normal"};
    for (const Setup& s : focusingSetups()) {
        Optics o = opticsOf(s.eye, s.axis, s.elements);
        int count = 0;
        Vec2 foci = focalDistances(o.product(), o.kOut, &count);
        INFO(s.name << ": foci " << foci.transpose());
        REQUIRE(count == 2);
        REQUIRE(foci[0] > 0.05);
        Counts c;
        for (int j = 0; j < 2; ++j)
            for (double delta : kDeltas) {
                double zt = foci[j] * (1.0 + delta);
                Vec3 at = o.out.origin + zt * o.out.direction;
                for (const Target& t : targetsAt(at, o.out.direction))
                    for (double step : {1e-2, 1e-3, 1e-4, 1e-6}) {
                        double k = 1;
                        std::vector<Ray> rays = subPencil(s, step, k);
                        REQUIRE(rays.size() >= 2);
                        // The pencil's own axial ray must be the one the optics were built for.
                        REQUIRE((rays[0].origin - o.out.origin).norm() < 1e-12);
                        INFO("focus " << j << " delta " << delta << " step " << step);
                        checkPencil(t, rays, k, wp, wn, c);
                    }
            }
        std::cout << "[stress] caustics, " << s.name << ": foci " << foci[0] << " and " << foci[1] << "; " << c.built
                  << " models built, " << c.buildRefused << " refused; " << c.predicted << " rays predicted, "
                  << c.refused << " refused" << std::endl;
        // Not vacuous: most narrow pencils are predicted even at the focus.
        CHECK(c.predicted > c.refused);
    }
}

TEST_CASE("caustics: grazing axial rays on the target: within the bound or refused", "[stress][caustic]") {
    Worst wp{"grazing targets: paraxial hit point (relative to depth)"}, wn{"grazing targets: paraxial normal"};
    Counts c;
    const Vec3 eye(0.1, -0.2, -4);
    // cos(incidence) of the axial ray from 0.5 down to 1e-9 on a plane and a sphere.
    for (double cosI : {0.5, 0.1, 1e-2, 2e-3, 1.001e-3, 0.999e-3, 1e-4, 1e-6, 1e-9})
        for (bool sphere : {false, true}) {
            Vec3 a = Vec3(0.05, 0.1, 1).normalized(), side = perpendicularTo(a);
            Vec3 at = eye + 4.0 * a;
            double sinI = std::sqrt(1 - cosI * cosI);
            Vec3 n = (-cosI * a + sinI * side).normalized();
            Target t{sphere ? "grazing sphere" : "grazing plane", {}, !sphere};
            if (sphere) {
                t.p = spherePrimitive(at - 1.5 * n, 1.5);
                t.S = Vec3::Constant(1.5);
                t.T = at - 1.5 * n;
            } else {
                t.p.kind = PrimitiveKind::Plane;
                t.p.normal = n;
                t.p.planeD = -n.dot(at);
            }
            for (double step : {1e-2, 1e-3, 1e-5}) {
                Setup s{"eye", eye, a, {}};
                double k = 1;
                checkPencil(t, subPencil(s, step, k), 1.0, wp, wn, c);
            }
        }
    std::cout << "[stress] grazing targets: " << c.built << " models built, " << c.buildRefused << " refused; "
              << c.predicted << " rays predicted, " << c.refused << " refused" << std::endl;
    CHECK(c.buildRefused > 0);
    CHECK(c.predicted > 0);
}

namespace {

// The MPFR product of the same double factors, and the componentwise rounding bound of the
// double product (each step a 4x4 product: |fl(XY) - XY| <= gamma_4 |X||Y|).
using MMat = std::array<std::array<M, 4>, 4>;

MMat mmat(const SystemMatrix& t) {
    MMat r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r[i][j] = m(t(i, j));
    return r;
}

MMat mul(const MMat& a, const MMat& b) {
    MMat r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            M s = m(0);
            for (int k = 0; k < 4; ++k) s = s + a[i][k] * b[k][j];
            r[i][j] = s;
        }
    return r;
}

void checkProduct(const std::vector<SystemMatrix>& factors, Worst& w, SystemMatrix& product, MMat& exact) {
    product = SystemMatrix::Identity();
    exact = mmat(SystemMatrix::Identity());
    SystemMatrix magnitude = SystemMatrix::Identity();
    for (const SystemMatrix& f : factors) {
        product = f * product;
        exact = mul(mmat(f), exact);
        magnitude = f.cwiseAbs() * magnitude;
    }
    const double gamma4 = 4 * u / (1 - 4 * u);
    SystemMatrix bound = 2.0 * double(factors.size() - 1) * gamma4 * magnitude;
    double errB = 0, sizeB = 0, boundB = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double err = std::abs(dbl(m(product(i, j)) - exact[i][j]));
            INFO("entry " << i << "," << j << ": " << product(i, j) << " exact " << dbl(exact[i][j]) << " bound "
                          << bound(i, j));
            CHECK(err <= bound(i, j));
            CHECK(std::isfinite(product(i, j)));
            if (i < 2 && j >= 2) {
                errB = std::max(errB, err);
                sizeB = std::max(sizeB, std::abs(dbl(exact[i][j])));
                boundB = std::max(boundB, bound(i, j));
            }
        }
    // Normwise on B (entrywise it is singular at a focus): max |dB| / max |B|.
    w.add(errB, sizeB, boundB);
}

// focalDistances' forward error bound for the double matrix t against its exact roots.
// Coefficients a = det D, c = det B (two products and a difference: 3u times the sum of the
// products' magnitudes), beta (four products, three sums: 4u times the sum of magnitudes);
// disc = beta^2 - 4ac: 2u(beta^2 + 4|ac|) + 2|beta| e_b + 4(|a| e_c + |c| e_a); s = sqrt(disc):
// min(e_disc / 2s, sqrt(e_disc)) + u s; q = -(beta + sign s)/2 (no cancellation): (e_b + e_s)/2
// + u|q|; then q/a and c/q: relative |dq|/|q| + e_a/|a| (or e_c/|c|) + u, and the factor k': u.
struct FocalOracle {
    std::vector<double> roots; // exact real roots z, ascending
    double discExact = 0, discBand = 0;
    std::vector<double> bounds;
};

// focalDistances first scales B and D exactly by powers of two (largest entries in [1, 2)); the
// bound is derived for the scaled problem, whose roots are the true ones times 2^(eD - eB).
FocalOracle focalOracle(const SystemMatrix& t, double kOut0) {
    Mat2 B = t.block<2, 2>(0, 2), D = t.block<2, 2>(2, 2);
    double sB = B.cwiseAbs().maxCoeff(), sD = D.cwiseAbs().maxCoeff();
    if (sD == 0) return {};
    const int eB = sB > 0 ? std::ilogb(sB) : 0, eD = std::ilogb(sD);
    B = B.unaryExpr([eB](double x) { return std::scalbn(x, -eB); });
    D = D.unaryExpr([eD](double x) { return std::scalbn(x, -eD); });
    // The scale goes into k' (exact in MPFR; in double once more u, covered by the 2u below).
    REQUIRE(std::abs(eB - eD) < 1000);
    const double kOut = kOut0 * std::ldexp(1.0, eB - eD);
    M a = m(D(0, 0)) * m(D(1, 1)) - m(D(0, 1)) * m(D(1, 0));
    M c = m(B(0, 0)) * m(B(1, 1)) - m(B(0, 1)) * m(B(1, 0));
    M beta = m(B(0, 0)) * m(D(1, 1)) + m(D(0, 0)) * m(B(1, 1)) - m(B(0, 1)) * m(D(1, 0)) - m(D(0, 1)) * m(B(1, 0));
    double ea = 3 * u * (std::abs(D(0, 0) * D(1, 1)) + std::abs(D(0, 1) * D(1, 0)));
    double ec = 3 * u * (std::abs(B(0, 0) * B(1, 1)) + std::abs(B(0, 1) * B(1, 0)));
    double eb = 4 * u *
                (std::abs(B(0, 0) * D(1, 1)) + std::abs(D(0, 0) * B(1, 1)) + std::abs(B(0, 1) * D(1, 0)) +
                 std::abs(D(0, 1) * B(1, 0)));
    double ad = std::abs(dbl(a)), cd = std::abs(dbl(c)), bd = std::abs(dbl(beta));
    FocalOracle f;
    M k = m(kOut0) * m(std::ldexp(1.0, eB - eD));
    if (a == 0) {
        if (beta != 0) {
            f.roots.push_back(dbl(-c / beta * k));
            double rel = eb / bd + ec / std::max(cd, 1e-300) + 3 * u;
            f.bounds.push_back(2 * rel * std::abs(f.roots.back()) + 2 * (ec / bd) * kOut);
        }
        return f;
    }
    M disc = beta * beta - m(4) * a * c;
    f.discExact = dbl(disc);
    f.discBand = 2 * u * (bd * bd + 4 * ad * cd) + 2 * bd * eb + 4 * (ad * ec + cd * ea);
    if (disc < 0) return f;
    M sq = msqrt(disc);
    double s = dbl(sq);
    double es = (s > 0 ? std::min(f.discBand / (2 * s), std::sqrt(f.discBand)) : std::sqrt(f.discBand)) + u * s;
    M q = beta >= 0 ? M(-(beta + sq) / m(2)) : M(-(beta - sq) / m(2));
    double qd = std::abs(dbl(q));
    double eq = 0.5 * (eb + es) + u * qd;
    std::vector<std::pair<double, double>> rb;
    if (q != 0) {
        double z1 = dbl(q / a * k), z2 = dbl(c / q * k);
        rb.push_back({z1, 2 * (eq / qd + ea / ad + 2 * u) * std::abs(z1)});
        // c/q for a tiny c: its absolute error e_c / |q| is the term that matters.
        rb.push_back({z2, 2 * ((eq / qd + 2 * u) * std::abs(z2) + ec / qd * kOut)});
    }
    std::sort(rb.begin(), rb.end());
    for (auto& [z, b] : rb) f.roots.push_back(z), f.bounds.push_back(b);
    return f;
}

void checkFoci(const SystemMatrix& t, double kOut, Worst& w) {
    int count = -1;
    Vec2 z = focalDistances(t, kOut, &count);
    REQUIRE(z.allFinite());
    REQUIRE(count >= 0);
    REQUIRE(count <= 2);
    FocalOracle f = focalOracle(t, kOut);
    INFO("T\n" << t << "\nfoci " << z.transpose() << " count " << count << "; exact roots " << f.roots.size()
               << " disc " << f.discExact << " band " << f.discBand);
    if (std::abs(f.discExact) > f.discBand) {
        ++w.decided;
        // Roots that overflow a double are dropped; none here is near that.
        int finite = 0;
        for (double r : f.roots) finite += std::isfinite(r);
        CHECK(count == finite);
    } else {
        ++w.banded;
    }
    for (int i = 0; i < count; ++i) {
        REQUIRE_FALSE(f.roots.empty());
        std::size_t best = 0;
        for (std::size_t r = 1; r < f.roots.size(); ++r)
            if (std::abs(f.roots[r] - z[i]) < std::abs(f.roots[best] - z[i])) best = r;
        double err = std::abs(z[i] - f.roots[best]);
        w.add(err, f.roots[best], f.bounds[best]);
        INFO("focus " << z[i] << " exact " << f.roots[best] << " error " << err << " bound " << f.bounds[best]);
        CHECK(err <= f.bounds[best]);
    }
}

} // namespace

TEST_CASE("caustics: system matrices of pencils focused onto their reference plane", "[stress][caustic][system]") {
    Worst wp{"focused system matrices: B block (normwise)"}, wf{"focused system matrices: focal distances"};
    for (const Setup& s : focusingSetups()) {
        Optics o = opticsOf(s.eye, s.axis, s.elements);
        int count = 0;
        Vec2 foci = focalDistances(o.product(), o.kOut, &count);
        REQUIRE(count == 2);
        // How singular B gets: its least singular value against the transfer's scale z |D| / k'.
        double smallestB = 1e300;
        for (int j = 0; j < 2; ++j)
            for (double delta : kDeltas) {
                std::vector<SystemMatrix> factors = o.factors;
                factors.push_back(transferMatrix(foci[j] * (1.0 + delta), o.kOut));
                SystemMatrix t;
                MMat exact;
                INFO(s.name << ": focus " << j << " delta " << delta);
                checkProduct(factors, wp, t, exact);
                // At the focus one focal distance is ~0: B is singular there.
                checkFoci(t, o.kOut, wf);
                Eigen::JacobiSVD<Mat2> svB(t.block<2, 2>(0, 2)), svD(t.block<2, 2>(2, 2));
                double scale = foci[j] * svD.singularValues()[0] / o.kOut;
                smallestB = std::min(smallestB, svB.singularValues()[1] / scale);
            }
        std::cout << "[stress] focused system matrices, " << s.name << ": least singular value of B "
                  << smallestB << " of z |D| / k'" << std::endl;
        CHECK(smallestB < 1e-9); // the sweep did reach the singular B
    }
}

TEST_CASE("caustics: collimated pencils (singular direction block D) have finite or no foci", "[stress][caustic][system]") {
    Worst wf{"collimated pencils: focal distances"};
    // A glass ball (n = 1.5, R = 1) with the eye at its front focal point, 1.5 from the centre
    // (paraxial), nearly on axis: the pencil leaves nearly collimated and D is nearly 0; moving
    // the eye by delta sends the foci toward infinity (~1 / delta).
    const std::vector<Element> ball{{Vec3::Zero(), 1.0, 1.5, false}, {Vec3::Zero(), 1.0, 1.0, false}};
    double smallestDetD = 1e300;
    for (double delta : kDeltas)
        for (double tilt : {0.0, 1e-3, 0.05}) {
            if (delta < -0.3) continue; // the eye would be inside the ball
            Optics o = opticsOf(Vec3(0, 0, -1.5 * (1 + delta)), Vec3(tilt, 0.3 * tilt, 1), ball);
            SystemMatrix t = o.product();
            INFO("delta " << delta << " tilt " << tilt);
            checkFoci(t, o.kOut, wf);
            smallestDetD = std::min(smallestDetD, std::abs(t.block<2, 2>(2, 2).determinant()));
        }
    // Exactly singular D: zero, rank one, and det D underflowing to 0 or nearly so.
    Mat2 B;
    B << 0.7, 0.1, -0.2, 1.3;
    for (Mat2 D : {Mat2(Mat2::Zero()), Mat2(Vec2(1.0, 0.0).asDiagonal()), Mat2(Vec2(0.0, -2.0).asDiagonal()),
                   Mat2((Mat2() << 1.0, 2.0, 0.5, 1.0).finished()), Mat2(Vec2(1.0, 1e-200).asDiagonal()),
                   Mat2(Vec2(1e-170, 1e-170).asDiagonal()), Mat2(Vec2(1.0, 1e-12).asDiagonal())}) {
        SystemMatrix t = SystemMatrix::Identity();
        t.block<2, 2>(0, 2) = B;
        t.block<2, 2>(2, 2) = D;
        INFO("D\n" << D);
        checkFoci(t, 1.0, wf);
        int count = -1;
        focalDistances(t, 1.0, &count);
        if (D == Mat2::Zero()) CHECK(count == 0);
    }
    std::cout << "[stress] collimated pencils: smallest |det D| of the ball lens sweep " << smallestDetD << std::endl;
    CHECK(smallestDetD < 1e-9);
}
