// The closed-form curvature of quadrics (pencil-math.md, "Exact curvature of quadrics":
// W_ij = t_i^T A t_j / |A x + b|, Q = sign(g.d) W) against two oracles that never look at A's
// second derivatives the way our code does:
//  1. CGAL's Monge_via_jet_fitting on points of the exact surface (found by Newton projection
//     of random nearby points onto F = 0), a least-squares degree-4 jet fit;
//  2. a fine OpenMesh triangulation of the surface around the point (vertices solved onto
//     F = 0 along the normal) with the discrete operators of Meyer, Desbrun, Schroeder and Barr
//     (2003): angle deficit over the mixed area for the Gaussian curvature, the cotangent
//     Laplacian for the mean curvature.
//
// Sign conventions, all stated w.r.t. a unit normal n:
//  - ours: the shape operator S = dn/du, so a sphere with the outward normal has +1/R;
//  - CGAL: the Monge form z = (k1 x^2 + k2 y^2)/2 + ... along its normal, i.e. k = n.X_uu,
//    so CGAL's k is minus ours for the same normal; comply_wrt_given_normal() flips its normal
//    (and swaps d1/d2) to ours. CGAL's maximal direction d1 (k1 >= k2) is therefore the
//    direction of OUR minimal eigenvalue;
//  - Meyer: the cotangent Laplacian of the position is the mean-curvature normal 2 H n with
//    H = (k1 + k2)/2 in our convention (positive for a sphere with the outward normal).
//
// Our values are taken from curvatureMatrix() and makeInterface() only (never re-derived).
#include "SystemMatrix.h"

#ifndef CGAL_EIGEN3_ENABLED
#define CGAL_EIGEN3_ENABLED 1 // Eigen as the SVD backend of the jet fitting (no LAPACK here)
#endif
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace pencil;
using namespace pencil::pencils;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Jet fitting on exact samples within a radius r = kJetRadius * L (L: the length scale of the
// surface there, about its smallest radius of curvature): a degree-4 jet leaves out the
// fifth-order terms, which move the fitted second-order coefficients by O(r^3 / L^4), so the
// curvatures are good to about (r/L)^3 / L = 1e-6 / L. (Measured: below 1e-8 / L.)
constexpr double kJetRadius = 0.01;
double jetTolerance(double scale) { return kJetRadius * kJetRadius * kJetRadius / scale; }

// ---------------------------------------------------------------------------------------------
// Surfaces and points on them

struct Case {
    std::string name;
    Quadric q;                 // world space
    std::vector<Vec3> points;  // on the world surface
    double scale;              // a length of the order of the smallest radius of curvature there
};

// A canonical quadric with points given on it in object space, mapped by an affine transform.
Case makeCase(std::string name, const Quadric& local, const std::vector<Vec3>& localPoints, const Transform& t,
              double scale) {
    Case c{std::move(name), local.transformed(t), {}, scale};
    for (const Vec3& p : localPoints) c.points.push_back(t.point(p));
    return c;
}

Quadric pov(std::initializer_list<double> k) {
    double a[10];
    std::copy(k.begin(), k.end(), a);
    return Quadric::fromPovCoefficients(a);
}

Transform tilt(const Vec3& degrees, const Vec3& shift) {
    return Transform::rotation(degrees).then(Transform::translation(shift));
}

std::vector<Case> cases() {
    std::vector<Case> out;
    {   // Sphere, centre off the origin.
        Vec3 centre(0.3, -0.2, 1.1);
        double r = 1.7;
        std::vector<Vec3> p;
        for (Vec3 d : {Vec3(1, 0, 0), Vec3(0.3, -0.8, 0.52), Vec3(-0.61, 0.2, -0.77), Vec3(0.1, 0.05, 1)})
            p.push_back(centre + r * d.normalized());
        out.push_back(makeCase("sphere", Quadric::sphere(centre, r), p, Transform(), r));
    }
    {   // Ellipsoid: unit sphere scaled non-uniformly, rotated and translated.
        Vec3 axes(1.6, 0.8, 1.2);
        Transform t = Transform::scaling(axes).then(tilt(Vec3(25, -40, 70), Vec3(1, -2, 0.5)));
        std::vector<Vec3> p;
        for (auto [u, v] : {std::pair{0.3, 0.2}, {1.1, -0.6}, {2.5, 0.9}, {-2.0, -1.2}, {0.0, 0.0}})
            p.push_back(Vec3(std::cos(u) * std::cos(v), std::sin(u) * std::cos(v), std::sin(v)));
        out.push_back(makeCase("ellipsoid", Quadric::sphere(Vec3::Zero(), 1.0), p, t, 0.4));
    }
    {   // Hyperboloid of one sheet x^2/a^2 + y^2/b^2 - z^2/c^2 = 1.
        double a = 1.0, b = 1.5, c = 0.8;
        Quadric q = pov({1 / (a * a), 1 / (b * b), -1 / (c * c), 0, 0, 0, 0, 0, 0, -1});
        std::vector<Vec3> p;
        for (auto [s, u] : {std::pair{0.0, 0.0}, {0.4, 0.7}, {-0.6, 2.2}, {0.8, -1.9}})
            p.push_back(Vec3(a * std::cosh(s) * std::cos(u), b * std::cosh(s) * std::sin(u), c * std::sinh(s)));
        out.push_back(makeCase("hyperboloid of one sheet", q, p, tilt(Vec3(-15, 30, 5), Vec3(0.2, 0.4, -1)), 0.5));
    }
    {   // Hyperboloid of two sheets z^2/c^2 - x^2/a^2 - y^2/b^2 = 1 (both sheets).
        double a = 0.9, b = 1.3, c = 0.7;
        Quadric q = pov({-1 / (a * a), -1 / (b * b), 1 / (c * c), 0, 0, 0, 0, 0, 0, -1});
        std::vector<Vec3> p;
        for (auto [s, u, sheet] : {std::tuple{0.0, 0.0, 1.0}, {0.5, 0.4, 1.0}, {0.7, 2.6, -1.0}, {0.3, -1.2, -1.0}})
            p.push_back(Vec3(a * std::sinh(s) * std::cos(u), b * std::sinh(s) * std::sin(u), sheet * c * std::cosh(s)));
        out.push_back(makeCase("hyperboloid of two sheets", q, p, tilt(Vec3(40, 10, -60), Vec3(-1, 0, 2)), 0.5));
    }
    {   // Elliptic paraboloid with a cross term and linear terms: z = f(x, y).
        // 0.5 x^2 + 0.8 y^2 + 0.3 xy + 0.2 x - 0.4 y - z + 0.1 = 0
        Quadric q = pov({0.5, 0.8, 0, 0.3, 0, 0, 0.2, -0.4, -1, 0.1});
        auto f = [](double x, double y) { return 0.5 * x * x + 0.8 * y * y + 0.3 * x * y + 0.2 * x - 0.4 * y + 0.1; };
        std::vector<Vec3> p;
        for (auto [x, y] : {std::pair{-0.2, 0.25}, {0.0, 0.0}, {0.7, -0.4}, {-1.1, 0.9}})
            p.push_back(Vec3(x, y, f(x, y)));
        out.push_back(makeCase("elliptic paraboloid", q, p, tilt(Vec3(10, -20, 35), Vec3(0.5, 0.5, 0.5)), 0.6));
    }
    {   // Hyperbolic paraboloid (saddle) with an xz cross term and linear terms:
        // 0.6 x^2 - 0.4 y^2 + 0.2 xz - 0.3 x + 0.5 y + z - 0.2 = 0  =>  z = (0.2 + 0.3x - 0.5y - 0.6x^2 + 0.4y^2)/(1 + 0.2x)
        Quadric q = pov({0.6, -0.4, 0, 0, 0.2, 0, -0.3, 0.5, 1, -0.2});
        auto f = [](double x, double y) { return (0.2 + 0.3 * x - 0.5 * y - 0.6 * x * x + 0.4 * y * y) / (1 + 0.2 * x); };
        std::vector<Vec3> p;
        for (auto [x, y] : {std::pair{0.25, -0.625}, {0.0, 0.0}, {0.8, 0.3}, {-0.7, -1.0}})
            p.push_back(Vec3(x, y, f(x, y)));
        out.push_back(makeCase("hyperbolic paraboloid", q, p, tilt(Vec3(-30, 15, 80), Vec3(0, -1, 0.3)), 0.6));
    }
    {   // Circular cylinder x^2 + y^2 = R^2, tilted.
        double r = 0.9;
        Quadric q = pov({1, 1, 0, 0, 0, 0, 0, 0, 0, -r * r});
        std::vector<Vec3> p;
        for (auto [u, z] : {std::pair{0.0, 0.0}, {1.3, 0.7}, {-2.4, -1.5}})
            p.push_back(Vec3(r * std::cos(u), r * std::sin(u), z));
        out.push_back(makeCase("circular cylinder", q, p, tilt(Vec3(35, -25, 50), Vec3(2, 1, -1)), r));
    }
    {   // Elliptic cylinder (non-uniform scale of a circular one), rotated: one zero curvature too.
        Quadric q = pov({1, 1, 0, 0, 0, 0, 0, 0, 0, -1});
        Transform t = Transform::scaling(Vec3(1.4, 0.7, 1)).then(tilt(Vec3(60, 20, -10), Vec3(-0.5, 0, 1)));
        std::vector<Vec3> p;
        for (auto [u, z] : {std::pair{0.4, 0.0}, {1.9, 1.2}, {-0.9, -0.4}})
            p.push_back(Vec3(std::cos(u), std::sin(u), z));
        out.push_back(makeCase("elliptic cylinder", q, p, t, 0.35));
    }
    return out;
}

// A right-handed frame (t1, t2, n) at x with n = grad F / |grad F|; t1 rotated by `spin` from a
// fixed helper so that the tangent basis is nothing special.
struct Frame {
    Vec3 t1, t2, n;
};

Frame frameAt(const Quadric& q, const Vec3& x, double spin = 0.0) {
    Frame f;
    f.n = q.gradient(x).normalized();
    Vec3 helper = std::abs(f.n.x()) < 0.8 ? Vec3::UnitX() : Vec3::UnitY();
    Vec3 a = f.n.cross(helper).normalized();
    Vec3 b = f.n.cross(a);
    f.t1 = std::cos(spin) * a + std::sin(spin) * b;
    f.t2 = f.n.cross(f.t1);
    return f;
}

// ---------------------------------------------------------------------------------------------
// Curvature in a common form: the shape operator dN/du w.r.t. a given unit normal, as the 3x3
// tensor kMin dMin dMin^T + kMax dMax dMax^T on the tangent plane.

struct Curvature {
    double kMin = 0, kMax = 0;
    Vec3 dMin = Vec3::Zero(), dMax = Vec3::Zero();
    double gaussian() const { return kMin * kMax; }
    double mean() const { return 0.5 * (kMin + kMax); }
    Mat2 inBasis(const Vec3& t1, const Vec3& t2) const {
        Eigen::Matrix3d s = kMin * dMin * dMin.transpose() + kMax * dMax * dMax.transpose();
        Mat2 m;
        m << t1.dot(s * t1), t1.dot(s * t2), t2.dot(s * t1), t2.dot(s * t2);
        return m;
    }
};

// Ours: eigen-decomposition of a 2x2 curvature matrix written in (t1, t2).
Curvature fromMatrix(const Mat2& w, const Vec3& t1, const Vec3& t2) {
    Eigen::SelfAdjointEigenSolver<Mat2> es(0.5 * (w + w.transpose()));
    Curvature c;
    c.kMin = es.eigenvalues()[0];
    c.kMax = es.eigenvalues()[1];
    c.dMin = (es.eigenvectors()(0, 0) * t1 + es.eigenvectors()(1, 0) * t2).normalized();
    c.dMax = (es.eigenvectors()(0, 1) * t1 + es.eigenvectors()(1, 1) * t2).normalized();
    return c;
}

// ---------------------------------------------------------------------------------------------
// Oracle 1: CGAL jet fitting on points of the exact surface.

// Newton projection onto F = 0 along the gradient (converges quadratically near the surface).
Vec3 projectOnto(const Quadric& q, Vec3 x) {
    for (int it = 0; it < 50; ++it) {
        Vec3 g = q.gradient(x);
        double step = q.value(x) / g.squaredNorm();
        x -= step * g;
        if (std::abs(step) * g.norm() < 1e-15 * (1.0 + x.norm())) break;
    }
    return x;
}

using Kernel = CGAL::Simple_cartesian<double>;
using MongeFit = CGAL::Monge_via_jet_fitting<Kernel>;

Vec3 toEigen(const Kernel::Vector_3& v) { return Vec3(v.x(), v.y(), v.z()); }

// `radius`: the neighbourhood sampled; `normal`: the normal our sign is stated against.
Curvature jetFit(const Quadric& q, const Vec3& x0, const Vec3& normal, double radius, unsigned seed,
                 std::size_t degree = 4, std::size_t count = 300) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    std::vector<Kernel::Point_3> pts;
    pts.emplace_back(x0.x(), x0.y(), x0.z()); // the fit's origin is over the first point
    while (pts.size() < count) {
        Vec3 offset(uni(rng), uni(rng), uni(rng));
        if (offset.norm() > 1.0) continue;
        Vec3 y = projectOnto(q, x0 + radius * offset);
        REQUIRE(std::abs(q.value(y)) < 1e-12 * (1.0 + y.squaredNorm()));
        if ((y - x0).norm() > 1.5 * radius) continue; // stay on the local sheet
        pts.emplace_back(y.x(), y.y(), y.z());
    }
    MongeFit fit;
    MongeFit::Monge_form form = fit(pts.begin(), pts.end(), degree, 2);
    form.comply_wrt_given_normal(Kernel::Vector_3(normal.x(), normal.y(), normal.z()));
    REQUIRE(toEigen(form.normal_direction()).dot(normal) > 0.999);
    REQUIRE((Vec3(form.origin().x(), form.origin().y(), form.origin().z()) - x0).norm() < 1e-6 * radius);
    Curvature c;
    // CGAL's k is n.X_uu: minus our dN/du. Its maximal k1 is our minimum.
    c.kMin = -form.principal_curvatures(0);
    c.kMax = -form.principal_curvatures(1);
    c.dMin = toEigen(form.maximal_principal_direction()).normalized();
    c.dMax = toEigen(form.minimal_principal_direction()).normalized();
    return c;
}

// ---------------------------------------------------------------------------------------------
// Oracle 2: discrete curvature at the centre of a triangulated patch (OpenMesh, double points).

struct DoubleTraits : public OpenMesh::DefaultTraits {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
};
using Mesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

Vec3 toEigen(const OpenMesh::Vec3d& p) { return Vec3(p[0], p[1], p[2]); }

// Height of the surface over x0 + p along n: the root of F(x0 + p + s n) = 0 nearest 0.
double heightAlong(const Quadric& q, const Vec3& base, const Vec3& n) {
    double a = n.dot(q.A * n), b = n.dot(q.A * base + q.b), c = q.value(base);
    if (std::abs(a) < 1e-14 * std::abs(b)) return -0.5 * c / b;
    double disc = b * b - a * c;
    REQUIRE(disc >= 0);
    // Stable form of the small root: s = -c / (b + sign(b) sqrt(disc)).
    double den = b + std::copysign(std::sqrt(disc), b);
    return -c / den;
}

struct MeshPatch {
    Mesh mesh;
    Mesh::VertexHandle centre;
};

// An equilateral lattice of spacing h in the tangent plane (rotated by `spin`), `rings` cells
// out, each vertex lifted onto the surface along n; faces counter-clockwise about n.
MeshPatch tessellate(const Quadric& q, const Vec3& x0, const Frame& f, double h, double spin, int rings = 4) {
    MeshPatch m;
    Vec3 e1 = std::cos(spin) * f.t1 + std::sin(spin) * f.t2;
    Vec3 e2 = f.n.cross(e1);
    Vec3 a = h * e1, b = h * (0.5 * e1 + 0.5 * std::sqrt(3.0) * e2);
    std::map<std::pair<int, int>, Mesh::VertexHandle> vh;
    for (int i = -rings; i <= rings; ++i)
        for (int j = -rings; j <= rings; ++j) {
            Vec3 base = x0 + i * a + j * b;
            Vec3 p = base + heightAlong(q, base, f.n) * f.n;
            vh[{i, j}] = m.mesh.add_vertex(Mesh::Point(p.x(), p.y(), p.z()));
        }
    for (int i = -rings; i < rings; ++i)
        for (int j = -rings; j < rings; ++j) {
            m.mesh.add_face(vh[{i, j}], vh[{i + 1, j}], vh[{i, j + 1}]);
            m.mesh.add_face(vh[{i + 1, j}], vh[{i + 1, j + 1}], vh[{i, j + 1}]);
        }
    m.centre = vh[{0, 0}];
    return m;
}

struct Discrete {
    double gaussian = 0, mean = 0; // mean w.r.t. the mesh's own (face-orientation) normal
    Vec3 normal = Vec3::Zero();    // area-weighted face normal at the centre
    double area = 0;               // mixed area
};

double cotangent(const Vec3& u, const Vec3& v) { return u.dot(v) / u.cross(v).norm(); }

// Meyer et al. 2003: K = (2 pi - sum theta_j) / A_mixed,
// 2 H n = 1/(2 A_mixed) sum_j (cot alpha_j + cot beta_j)(x_i - x_j).
Discrete discreteCurvature(const Mesh& mesh, Mesh::VertexHandle v) {
    REQUIRE(!mesh.is_boundary(v));
    REQUIRE(mesh.valence(v) == 6);
    double angleSum = 0, area = 0;
    Vec3 laplace = Vec3::Zero(), normal = Vec3::Zero();
    for (Mesh::FaceHandle fh : mesh.vf_range(v)) {
        // The face's vertices in their counter-clockwise order, starting at v.
        std::vector<Vec3> c;
        int at = -1;
        for (Mesh::VertexHandle w : mesh.fv_range(fh)) {
            if (w == v) at = static_cast<int>(c.size());
            c.push_back(toEigen(mesh.point(w)));
        }
        REQUIRE(c.size() == 3);
        REQUIRE(at >= 0);
        Vec3 p = c[at], qv = c[(at + 1) % 3], r = c[(at + 2) % 3];
        normal += (qv - p).cross(r - p); // twice the area times the unit face normal
        double faceArea = 0.5 * (qv - p).cross(r - p).norm();
        double angleP = std::atan2((qv - p).cross(r - p).norm(), (qv - p).dot(r - p));
        double cotQ = cotangent(p - qv, r - qv), cotR = cotangent(p - r, qv - r);
        angleSum += angleP;
        // Edge p-r is opposite q, edge p-q opposite r.
        laplace += cotQ * (p - r) + cotR * (p - qv);
        bool obtuseP = (qv - p).dot(r - p) < 0, obtuseQ = (p - qv).dot(r - qv) < 0, obtuseR = (p - r).dot(qv - r) < 0;
        if (!obtuseP && !obtuseQ && !obtuseR)
            area += 0.125 * ((r - p).squaredNorm() * cotQ + (qv - p).squaredNorm() * cotR);
        else
            area += obtuseP ? 0.5 * faceArea : 0.25 * faceArea;
    }
    Discrete d;
    d.area = area;
    d.normal = normal.normalized();
    d.gaussian = (2.0 * kPi - angleSum) / area;
    Vec3 meanNormal = laplace / (2.0 * area); // = 2 H n
    d.mean = 0.5 * meanNormal.dot(d.normal);
    return d;
}

// ---------------------------------------------------------------------------------------------
// Comparisons

// |sin| of the angle between two unit vectors, ignoring orientation.
double lineAngle(const Vec3& a, const Vec3& b) { return a.cross(b).norm(); }

// Principal curvatures, Gaussian and mean curvature, the tensor in (t1, t2) and the principal
// directions agree within `tol` (a curvature; K compared within tol * 2 |k|max).
void requireSame(const Curvature& ours, const Curvature& oracle, const Vec3& t1, const Vec3& t2, double tol) {
    double kmax = std::max(std::abs(oracle.kMin), std::abs(oracle.kMax));
    CHECK(ours.kMin == Approx(oracle.kMin).margin(tol));
    CHECK(ours.kMax == Approx(oracle.kMax).margin(tol));
    CHECK(ours.gaussian() == Approx(oracle.gaussian()).margin(2.0 * tol * kmax + tol * tol));
    CHECK(ours.mean() == Approx(oracle.mean()).margin(tol));
    Mat2 a = ours.inBasis(t1, t2), b = oracle.inBasis(t1, t2);
    CHECK((a - b).cwiseAbs().maxCoeff() < 2.0 * tol);
    // Directions only where they are defined well: an error e in the tensor turns the
    // eigenvectors by about e / (kMax - kMin).
    double gap = oracle.kMax - oracle.kMin;
    if (gap > 0.05 * kmax) {
        double angleTol = std::max(4.0 * tol / gap, 1e-6);
        CHECK(lineAngle(ours.dMin, oracle.dMin) < angleTol);
        CHECK(lineAngle(ours.dMax, oracle.dMax) < angleTol);
        CHECK(std::abs(ours.dMin.dot(oracle.dMax)) < angleTol); // not swapped
    }
}

} // namespace

// ---------------------------------------------------------------------------------------------

TEST_CASE("curvature of quadrics agrees with CGAL's Monge jet fitting", "[curvature][oracle]") {
    unsigned seed = 1;
    for (const Case& c : cases()) {
        for (std::size_t ip = 0; ip < c.points.size(); ++ip) {
            const Vec3& x = c.points[ip];
            INFO(c.name << ", point " << ip << " at " << x.transpose());
            REQUIRE(std::abs(c.q.value(x)) < 1e-10);
            Frame f = frameAt(c.q, x, 0.3 + 0.7 * ip);
            // curvatureMatrix with the ray along +n gives W itself (w.r.t. n = g/|g|).
            Mat2 w = curvatureMatrix(c.q, x, f.t1, f.t2, f.n);
            Curvature ours = fromMatrix(w, f.t1, f.t2);
            Curvature jet = jetFit(c.q, x, f.n, kJetRadius * c.scale, seed++);
            double tol = jetTolerance(c.scale);
            INFO("ours k = " << ours.kMin << ", " << ours.kMax << "; jet k = " << jet.kMin << ", " << jet.kMax);
            requireSame(ours, jet, f.t1, f.t2, tol);
            if (c.name.find("cylinder") != std::string::npos) {
                // One principal curvature vanishes (along the rulings), in both.
                CHECK(std::min(std::abs(ours.kMin), std::abs(ours.kMax)) < 1e-12 / c.scale);
                CHECK(std::min(std::abs(jet.kMin), std::abs(jet.kMax)) < tol);
            }
            // The result does not depend on the tangent basis (another spin, other handedness).
            Frame g = frameAt(c.q, x, 1.9 + 0.3 * ip);
            Curvature again = fromMatrix(curvatureMatrix(c.q, x, g.t2, g.t1, f.n), g.t2, g.t1);
            requireSame(again, jet, f.t1, f.t2, tol);
        }
    }
}

TEST_CASE("ray-oriented curvature matrices of interfaces agree with CGAL", "[curvature][oracle]") {
    // makeInterface orients N along the ray and writes Q = sign(g.d) W in its (t1, t2): the
    // oracle is asked for the shape operator of that same N.
    unsigned seed = 1000;
    for (const Case& c : cases()) {
        for (std::size_t ip = 0; ip < c.points.size(); ++ip) {
            const Vec3& x = c.points[ip];
            Frame f = frameAt(c.q, x, 0.1 * ip);
            struct Ray { Vec3 d; bool reflect; };
            std::vector<Ray> rays = {{(-f.n + 0.4 * f.t1 - 0.2 * f.t2).normalized(), false},
                                     {(f.n + 0.3 * f.t2).normalized(), false},
                                     {(-f.n - 0.5 * f.t1 + 0.6 * f.t2).normalized(), true},
                                     {-f.n, false}};
            for (std::size_t ir = 0; ir < rays.size(); ++ir) {
                INFO(c.name << ", point " << ip << ", ray " << ir);
                Interface i = makeInterface(c.q, x, rays[ir].d, 1.0, 1.5, rays[ir].reflect);
                REQUIRE(i.normal.dot(rays[ir].d) > 0);
                REQUIRE(std::abs(i.t1.dot(i.normal)) < 1e-12);
                REQUIRE(std::abs(i.t2.dot(i.normal)) < 1e-12);
                REQUIRE(std::abs(i.t1.dot(i.t2)) < 1e-12);
                Curvature ours = fromMatrix(i.Q, i.t1, i.t2);
                Curvature jet = jetFit(c.q, x, i.normal, kJetRadius * c.scale, seed++);
                requireSame(ours, jet, i.t1, i.t2, jetTolerance(c.scale));
            }
        }
    }
}

TEST_CASE("sphere sign convention: Q = -I/R when the centre of curvature is on the transmitted side",
          "[curvature][oracle]") {
    Vec3 centre(0.3, -0.2, 1.1);
    double radius = 1.7;
    Quadric q = Quadric::sphere(centre, radius);
    unsigned seed = 2000;
    for (Vec3 dir : {Vec3(1, 0, 0), Vec3(0.3, -0.8, 0.52), Vec3(-0.61, 0.2, -0.77)}) {
        Vec3 x = centre + radius * dir.normalized();
        Vec3 out = (x - centre).normalized();
        Vec3 side = out.cross(Vec3(0.2, 0.9, -0.3)).normalized();
        for (double s : {0.0, 0.5, -1.2}) {
            INFO("point " << x.transpose() << ", tilt " << s);
            // Entering: the ray goes inwards, N = -outward, the centre lies ahead (transmitted side).
            Interface in = makeInterface(q, x, (-out + s * side).normalized(), 1.0, 1.5, false);
            CHECK((in.Q + Mat2::Identity() / radius).cwiseAbs().maxCoeff() < 1e-12);
            // Leaving: the centre lies behind (incident side): Q = +I/R.
            Interface outI = makeInterface(q, x, (out + s * side).normalized(), 1.5, 1.0, false);
            CHECK((outI.Q - Mat2::Identity() / radius).cwiseAbs().maxCoeff() < 1e-12);
            // And the independent estimate agrees on the sign w.r.t. the ray's N.
            Curvature jetIn = jetFit(q, x, in.normal, kJetRadius * radius, seed++);
            Curvature jetOut = jetFit(q, x, outI.normal, kJetRadius * radius, seed++);
            double tol = jetTolerance(radius);
            CHECK(jetIn.kMin == Approx(-1.0 / radius).margin(tol));
            CHECK(jetIn.kMax == Approx(-1.0 / radius).margin(tol));
            CHECK(jetOut.kMin == Approx(1.0 / radius).margin(tol));
            CHECK(jetOut.kMax == Approx(1.0 / radius).margin(tol));
            requireSame(fromMatrix(in.Q, in.t1, in.t2), jetIn, in.t1, in.t2, tol);
            requireSame(fromMatrix(outI.Q, outI.t1, outI.t2), jetOut, outI.t1, outI.t2, tol);
            // Mirror from outside: the centre is behind the mirror, on the transmitted side of the
            // (unfolded) ray: Q = -I/R too.
            Interface mirror = makeInterface(q, x, (-out + s * side).normalized(), 1.0, 1.0, true);
            CHECK((mirror.Q + Mat2::Identity() / radius).cwiseAbs().maxCoeff() < 1e-12);
        }
    }
}

TEST_CASE("curvature of quadrics agrees with discrete curvature of an OpenMesh tessellation",
          "[curvature][oracle]") {
    for (const Case& c : cases()) {
        for (std::size_t ip = 0; ip < c.points.size(); ++ip) {
            const Vec3& x = c.points[ip];
            INFO(c.name << ", point " << ip << " at " << x.transpose());
            Frame f = frameAt(c.q, x, 0.5 + ip);
            Curvature ours = fromMatrix(curvatureMatrix(c.q, x, f.t1, f.t2, f.n), f.t1, f.t2);
            double spin = 0.37 + 0.45 * ip; // the lattice is not aligned with anything
            // Meyer's operators on a valence-6 lattice whose one-ring is point-symmetric in the
            // tangent plane converge as O(h^2) (Xu 2006): the error is C (h/L)^2 / L (K: / L^2).
            // Measured C <= 0.21 over these cases (the sphere's K is the worst; the cotangent H
            // is exact there up to round-off); the bound takes C = 0.5.
            double errK[2], errH[2];
            for (int level = 0; level < 2; ++level) {
                double h = (level == 0 ? 0.02 : 0.01) * c.scale;
                MeshPatch patch = tessellate(c.q, x, f, h, spin);
                Discrete d = discreteCurvature(patch.mesh, patch.centre);
                REQUIRE(d.normal.dot(f.n) > 0.999);
                double meanOurs = ours.mean() * (d.normal.dot(f.n) > 0 ? 1 : -1);
                errK[level] = std::abs(d.gaussian - ours.gaussian());
                errH[level] = std::abs(d.mean - meanOurs);
                INFO("h = " << h << ": K " << d.gaussian << " vs " << ours.gaussian() << ", H " << d.mean << " vs "
                            << meanOurs);
                double rel = 0.5 * (h / c.scale) * (h / c.scale); // 2e-4 at the coarse level
                double kTol = rel / (c.scale * c.scale), hTol = rel / c.scale;
                CHECK(errK[level] < kTol);
                CHECK(errH[level] < hTol);
                // Principal curvatures from K and H where they are not near an umbilic (there
                // sqrt(H^2 - K) amplifies the error).
                double disc = d.mean * d.mean - d.gaussian;
                double gapOurs = ours.kMax - ours.kMin;
                if (gapOurs > 0.3 / c.scale) {
                    double root = std::sqrt(std::max(disc, 0.0));
                    CHECK(d.mean - root == Approx(ours.kMin).margin(4.0 * hTol + kTol * c.scale));
                    CHECK(d.mean + root == Approx(ours.kMax).margin(4.0 * hTol + kTol * c.scale));
                }
            }
            // Halving h must shrink the error (by about 4); only where it is above round-off.
            if (errK[0] > 1e-9 / (c.scale * c.scale)) CHECK(errK[1] < 0.4 * errK[0]);
            if (errH[0] > 1e-9 / c.scale) CHECK(errH[1] < 0.4 * errH[0]);
        }
    }
}
