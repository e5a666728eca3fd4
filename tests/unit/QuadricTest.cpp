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
