#include "pencil/tracer/Quadric.h"

#include "TestScene.h"

#include <catch2/catch.hpp>

using namespace pencil;

TEST_CASE("a transformed sphere stays an exact quadric", "[tracer][quadric]") {
    auto p = test::parseText("sphere { <1, 2, 3>, 2 scale <1, 2, 3> rotate <10, 20, 30> translate <-1, 0, 4> }\n");
    const Object& o = *p.scene.objects.at(0);
    auto q = worldQuadric(o);
    REQUIRE(q);
    // Points of the object-space sphere, mapped to world space, satisfy the world quadric.
    for (int i = 0; i < 50; ++i) {
        double th = 0.3 + 0.11 * i, ph = 0.7 * i;
        Vec3 local = Vec3(1, 2, 3) + 2.0 * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        CHECK(std::abs(q->value(o.transform.point(local))) < 1e-9);
    }
    CHECK(q->value(o.transform.point(Vec3(1, 2, 3))) < 0); // inside is negative
}

TEST_CASE("POV-Ray quadric coefficients map to A, b, c", "[tracer][quadric]") {
    double k[10] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
    Quadric q = Quadric::fromPovCoefficients(k);
    Vec3 x(0.3, -0.7, 1.1);
    double direct = 1 * x.x() * x.x() + 2 * x.y() * x.y() + 3 * x.z() * x.z() + 4 * x.x() * x.y() +
                    5 * x.x() * x.z() + 6 * x.y() * x.z() + 7 * x.x() + 8 * x.y() + 9 * x.z() + 10;
    CHECK(q.value(x) == Approx(direct));
}

TEST_CASE("cylinders and cones have lateral quadrics", "[tracer][quadric]") {
    auto p = test::parseText("cylinder { <0,0,0>, <0,2,0>, 0.5 }\ncone { <0,0,0>, 1, <0,2,0>, 0.5 }\n");
    auto cyl = worldQuadric(*p.scene.objects[0]);
    auto cone = worldQuadric(*p.scene.objects[1]);
    REQUIRE(cyl);
    REQUIRE(cone);
    CHECK(std::abs(cyl->value(Vec3(0.5, 1.3, 0))) < 1e-12);
    CHECK(std::abs(cone->value(Vec3(0.75, 1.0, 0))) < 1e-12);
    CHECK(std::abs(cone->value(Vec3(0, 1.0, 1.0))) > 1e-3);
}

TEST_CASE("an ellipsoid's box holds its inside and is tight", "[tracer][quadric]") {
    // An ellipsoid built as the unit sphere under a known map, so its extent along each axis is
    // known exactly: the norm of the map's row k (the support function of M S^2 + t).
    auto p = test::parseText("sphere { 0, 1 matrix <1, 0.6, 0, 0, 1, 0.3, 0.5, 0, 1, 0.2, -0.4, 1.5> "
                             "scale <1.2, 0.6, 1> rotate <20, 30, 10> }\n");
    const Object& o = *p.scene.objects.at(0);
    auto q = worldQuadric(o);
    REQUIRE(q);
    Vec3 lo, hi;
    REQUIRE(q->insideBox(1e-10, lo, hi));
    const Eigen::Matrix3d M = o.transform.matrix.block<3, 3>(0, 0);
    const Vec3 t = o.transform.matrix.block<3, 1>(0, 3);
    for (int k = 0; k < 3; ++k) {
        const double extent = M.row(k).norm();
        CHECK(hi[k] - t[k] >= extent);
        CHECK(hi[k] - t[k] <= extent * (1 + 1e-5));
        CHECK(t[k] - lo[k] >= extent);
        CHECK(t[k] - lo[k] <= extent * (1 + 1e-5));
    }
    // Points of the surface and of the inside lie in the box.
    for (int i = 0; i < 200; ++i) {
        double th = 0.05 + 0.0157 * i, ph = 0.91 * i, r = i % 3 == 0 ? 0.5 : 1.0;
        Vec3 x = o.transform.point(r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
        CHECK(((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all()));
    }
}

TEST_CASE("quadrics whose inside is unbounded have no box", "[tracer][quadric]") {
    Vec3 lo, hi;
    // hyperboloid x^2 + y^2 - z^2 - 1, paraboloid x^2 + y^2 - z, a cylinder, an inside-out
    // ellipsoid (negative definite: its inside is the space around it), and an empty one
    // (x^2 + y^2 + z^2 + 1 > 0 everywhere).
    const double shapes[][10] = {{1, 1, -1, 0, 0, 0, 0, 0, 0, -1}, {1, 1, 0, 0, 0, 0, 0, 0, -1, 0},
                                 {1, 1, 0, 0, 0, 0, 0, 0, 0, -1}, {-1, -2, -1, 0, 0, 0, 0, 0, 0, 0.3},
                                 {1, 1, 1, 0, 0, 0, 0, 0, 0, 1}};
    for (const auto& k : shapes) CHECK_FALSE(Quadric::fromPovCoefficients(k).insideBox(1e-10, lo, hi));
}
