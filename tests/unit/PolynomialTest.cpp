// Roots of the quartics a torus gives, by POV-Ray's closed forms and by Sturm sequences,
// against roots known by construction.
#include "Polynomial.h"

#include "TestScene.h"
#include "SceneGeometry.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using namespace pencil;
using namespace pencil::exact;

namespace {

// Coefficients (leading first) of prod (x - r_i).
std::vector<double> fromRoots(const std::vector<double>& roots) {
    std::vector<double> c{1.0};
    for (double r : roots) {
        std::vector<double> next(c.size() + 1, 0.0);
        for (std::size_t i = 0; i < c.size(); ++i) {
            next[i] += c[i];
            next[i + 1] -= r * c[i];
        }
        c = next;
    }
    return c;
}

std::vector<double> solve(const std::vector<double>& c, bool sturm, double epsilon = 0.0) {
    double roots[4];
    int n = solvePolynomial(static_cast<int>(c.size()) - 1, c.data(), roots, sturm, epsilon);
    std::vector<double> out(roots, roots + n);
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

TEST_CASE("quartic roots: four distinct positive roots by Ferrari and by Sturm", "[polynomial]") {
    const std::vector<double> want{0.5, 1.25, 3.0, 7.5};
    for (bool sturm : {false, true}) {
        auto got = solve(fromRoots(want), sturm);
        REQUIRE(got.size() == 4);
        for (int i = 0; i < 4; ++i) CHECK(got[i] == Approx(want[i]).epsilon(1e-9));
    }
}

TEST_CASE("quartic roots: Sturm keeps only roots in [0, 1e7], the closed form all real ones", "[polynomial]") {
    auto c = fromRoots({-2.0, -0.5, 1.5, 4.0});
    auto ferrari = solve(c, false);
    REQUIRE(ferrari.size() == 4);
    CHECK(ferrari[0] == Approx(-2.0).epsilon(1e-9));
    auto sturm = solve(c, true);
    REQUIRE(sturm.size() == 2);
    CHECK(sturm[0] == Approx(1.5).epsilon(1e-12));
    CHECK(sturm[1] == Approx(4.0).epsilon(1e-12));
}

TEST_CASE("quartic roots: two real roots and a complex pair", "[polynomial]") {
    // (x - 1)(x - 3)(x^2 + 1)
    std::vector<double> c{1.0, -4.0, 4.0, -4.0, 3.0};
    for (bool sturm : {false, true}) {
        auto got = solve(c, sturm);
        REQUIRE(got.size() == 2);
        CHECK(got[0] == Approx(1.0).epsilon(1e-9));
        CHECK(got[1] == Approx(3.0).epsilon(1e-9));
    }
}

TEST_CASE("quartic roots: a constant term under epsilon times the linear one drops the root at zero", "[polynomial]") {
    // Roots 1e-7, 1, 2, 3: c4 / c3 ~ 1e-7 < 1e-4, so the origin's root is eliminated.
    auto c = fromRoots({1e-7, 1.0, 2.0, 3.0});
    auto got = solve(c, false, 1e-4);
    REQUIRE(got.size() == 3);
    CHECK(got[0] == Approx(1.0).epsilon(1e-5));
    auto kept = solve(c, false, 0.0);
    CHECK(kept.size() == 4);
}

TEST_CASE("quartic roots: small leading coefficients lower the degree", "[polynomial]") {
    std::vector<double> c{1e-12, 0.0, 1.0, -3.0, 2.0}; // x^2 - 3x + 2 after the drop
    auto got = solve(c, false);
    REQUIRE(got.size() == 2);
    CHECK(got[0] == Approx(1.0));
    CHECK(got[1] == Approx(2.0));
}

TEST_CASE("torus: depths along the axis of the hole and through the tube", "[polynomial][torus]") {
    auto p = test::parseText("torus { 2, 0.5 }\n");
    SceneGeometry g(p.scene);
    std::vector<Hit> scratch;
    RayCounters counters;
    // Along x at y = 0 from x = -5: the tube is crossed at x = -2.5, -1.5, 1.5, 2.5.
    std::vector<double> depths;
    Ray r{Vec3(-5, 0, 0), Vec3(1, 0, 0)};
    double travelled = 0;
    const Primitive* torus = nullptr;
    for (int i = 0; i < 6; ++i) {
        Hit h;
        if (!g.nearest(r, kBoundHuge, false, h, scratch, counters)) break;
        torus = h.primitive;
        travelled += h.depth;
        depths.push_back(travelled);
        r.origin = h.point;
    }
    REQUIRE(depths.size() == 4);
    CHECK(depths[0] == Approx(2.5).epsilon(1e-9));
    CHECK(depths[1] == Approx(3.5).epsilon(1e-9));
    CHECK(depths[2] == Approx(6.5).epsilon(1e-9));
    CHECK(depths[3] == Approx(7.5).epsilon(1e-9));
    // Down the y axis through the hole: nothing.
    Hit h;
    CHECK_FALSE(g.nearest(Ray{Vec3(0, 5, 0), Vec3(0, -1, 0)}, kBoundHuge, false, h, scratch, counters));
    // Inside the tube, outside it.
    REQUIRE(torus);
    CHECK(torus->inside(Vec3(2.2, 0.1, 0)));
    CHECK_FALSE(torus->inside(Vec3(0, 0, 0)));
    CHECK_FALSE(torus->inside(Vec3(2.0, 0.6, 0)));
}

TEST_CASE("polynomial roots above degree 4: Sturm sequences, positive roots only", "[polynomial]") {
    const std::vector<double> want{0.25, 0.75, 1.5, 2.0, 4.0, 9.0};
    auto c = fromRoots({-3.0, 0.25, 0.75, 1.5, 2.0, 4.0, 9.0}); // degree 7, one negative root
    auto got = solve(c, false);
    REQUIRE(got.size() == want.size());
    for (std::size_t i = 0; i < want.size(); ++i) CHECK(got[i] == Approx(want[i]).epsilon(1e-10));
}
