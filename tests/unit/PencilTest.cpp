// Pencil tracing's approximations against exact ray tracing: the residual of exactly traced
// rays against the system-matrix prediction must scale quadratically with the offset and stay
// under the predicted bound; the shading bound must enclose the lighting of every point and
// normal within the geometric bounds; the pencil volumes must never miss an object a ray meets.
#include "Departure.h"
#include "ErrorBudget.h"
#include "ExactTracer.h"
#include "ParaxialHit.h"
#include "PencilVolume.h"
#include "RayReach.h"
#include "ShadingBound.h"
#include "TestScene.h"
#include "pencil/tracer/Render.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sstream>

using namespace pencil;
using namespace pencil::pencils;

namespace {

struct Setup {
    Scene scene;
    std::unique_ptr<exact::SceneGeometry> geometry;
};

Setup load(const std::string& text) {
    Setup s{test::parseText(text).scene, nullptr};
    s.geometry = std::make_unique<exact::SceneGeometry>(s.scene);
    return s;
}

bool exactHit(const Setup& s, const exact::Ray& r, exact::Hit& hit) {
    std::vector<exact::Hit> scratch;
    exact::RayCounters counters;
    return s.geometry->nearest(r, exact::kBoundHuge, false, hit, scratch, counters);
}

// A unit vector perpendicular to d.
Vec3 perpendicular(const Vec3& d) {
    Vec3 h = std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    return d.cross(h).normalized();
}

struct Residuals {
    double point = 0, normal = 0;  // largest exact residual
    bool withinBound = true, predicted = true;
};

// Rays around the axial one: from the same eye turned by `angle` (a point pencil), or parallel
// and moved sideways by `offset` (as after a plane mirror), in eight directions around the axis.
Residuals residuals(const Setup& s, const exact::Ray& axial, double angle, double offset) {
    exact::Hit hit;
    REQUIRE(exactHit(s, axial, hit));
    ParaxialSurface model;
    REQUIRE(model.build(*hit.primitive, axial, hit, 1.0));
    Vec3 u = perpendicular(axial.direction), v = axial.direction.cross(u);
    Residuals r;
    for (int k = 0; k < 8; ++k) {
        double phi = k * M_PI / 4 + 0.3;
        Vec3 side = std::cos(phi) * u + std::sin(phi) * v;
        exact::Ray ray{axial.origin + offset * side, (axial.direction + angle * side).normalized()};
        exact::Hit h;
        REQUIRE(exactHit(s, ray, h));
        ParaxialPrediction p;
        if (!model.predict(ray, p)) {
            r.predicted = false;
            continue;
        }
        Vec3 n = exact::facingNormal(h, ray);
        double dp = (h.point - p.point).norm(), dn = (n - p.normal).norm();
        r.point = std::max(r.point, dp);
        r.normal = std::max(r.normal, dn);
        r.withinBound = r.withinBound && dp <= p.pointError && dn <= p.normalError;
    }
    return r;
}

void checkQuadratic(const Setup& s, const exact::Ray& axial, bool pointPencil) {
    double previous = 0;
    for (int i = 0; i < 5; ++i) {
        double e = 0.01 / std::pow(2.0, i);
        Residuals r = pointPencil ? residuals(s, axial, e, 0.0) : residuals(s, axial, 0.0, 5 * e);
        CAPTURE(i, e, r.point, r.normal);
        REQUIRE(r.predicted);
        CHECK(r.withinBound);
        if (i > 0 && previous > 1e-12) {
            // Halving the offset quarters the residual (second order), within rounding.
            double ratio = previous / r.point;
            CHECK(ratio > 3.3);
            CHECK(ratio < 4.8);
        }
        previous = r.point;
    }
}

} // namespace

TEST_CASE("paraxial hits: the residual against exact tracing is second order and within the predicted bound",
          "[pencil]") {
    SECTION("a sphere seen obliquely") {
        Setup s = load("sphere { <0.3, 0.1, 0>, 1 pigment { rgb 1 } }");
        exact::Ray axial{Vec3(0, 0, -6), Vec3(0.55, 0.3, 6).normalized()};
        checkQuadratic(s, axial, true);
        checkQuadratic(s, axial, false);
    }
    SECTION("a tilted ellipsoid with a non-uniform scale") {
        Setup s = load("sphere { 0, 1 scale <2, 0.7, 1.3> rotate <20, 35, 10> translate <0.2, 0, 1> pigment { rgb 1 } }");
        exact::Ray axial{Vec3(0.5, 1, -7), Vec3(0, -0.1, 1).normalized()};
        checkQuadratic(s, axial, true);
        checkQuadratic(s, axial, false);
    }
    SECTION("a plane at a grazing-ish angle") {
        Setup s = load("plane { <0.1, 1, 0.2>, -1 pigment { rgb 1 } }");
        exact::Ray axial{Vec3(0, 2, -5), Vec3(0, -0.4, 1).normalized()};
        checkQuadratic(s, axial, true);
        checkQuadratic(s, axial, false);
    }
    SECTION("a hyperboloid (a general quadric)") {
        Setup s = load("quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -1 pigment { rgb 1 } }");
        exact::Ray axial{Vec3(0.2, 0.3, -6), Vec3(0.05, 0, 1).normalized()};
        checkQuadratic(s, axial, true);
    }
}

TEST_CASE("paraxial hits: rays near the silhouette are not predicted", "[pencil]") {
    Setup s = load("sphere { 0, 1 pigment { rgb 1 } }");
    // The axial ray grazes the sphere: the model must refuse rather than give a wrong hit.
    exact::Ray axial{Vec3(0, 0, -5), (Vec3(0.99985, 0, 0) - Vec3(0, 0, -5)).normalized()};
    exact::Hit hit;
    if (exactHit(s, axial, hit)) {
        ParaxialSurface model;
        if (model.build(*hit.primitive, axial, hit, 1.0)) {
            exact::Ray ray{axial.origin, (axial.direction + Vec3(0.02, 0, 0)).normalized()};
            ParaxialPrediction p;
            CHECK_FALSE(model.predict(ray, p));
        }
    }
}

TEST_CASE("shading bound: the lighting of every point, normal and view within reach lies within it", "[pencil]") {
    Setup s = load(R"(
        light_source { <-4, 6, -5> color rgb <1, 0.9, 0.8> }
        light_source { <5, 3, -2> color rgb 0.6 spotlight point_at <0, 0, 0> radius 8 falloff 14 tightness 3 }
        light_source { <0, 10, 0> color rgb 0.3 parallel point_at <0, 0, 0> }
        light_source { <2, 4, -8> color rgb 0.5 fade_distance 3 fade_power 2 }
        sphere { 0, 1 pigment { rgb <0.8, 0.5, 0.3> }
                 finish { diffuse 0.7 brilliance 1.7 phong 0.6 phong_size 60 specular 0.4 roughness 0.03 metallic 0.5 } })");
    exact::ExactTracer tracer(s.scene, *s.geometry);
    exact::Hit sphereHit;
    REQUIRE(exactHit(s, exact::Ray{Vec3(0, 0, -5), Vec3(0, 0, 1)}, sphereHit));
    const exact::Primitive& prim = *sphereHit.primitive;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    auto randomUnit = [&]() {
        Vec3 v;
        do v = Vec3(uni(rng), uni(rng), uni(rng));
        while (v.squaredNorm() > 1 || v.squaredNorm() < 1e-6);
        return v.normalized();
    };
    exact::ShadowHints clear;
    clear.clearLights = ~std::uint64_t(0);
    std::vector<exact::Hit> scratch;
    exact::RayCounters counters;
    int checked = 0, bounded = 0;
    for (int trial = 0; trial < 400; ++trial) {
        Vec3 n = randomUnit();
        Vec3 view = (-n + 0.8 * randomUnit()).normalized();
        if (view.dot(n) >= -0.05) continue;
        Vec3 point = n; // on the unit sphere
        double dp = std::pow(10.0, -4 + 2 * std::abs(uni(rng))), dn = std::pow(10.0, -4 + 2 * std::abs(uni(rng)));
        double dd = trial % 2 ? std::pow(10.0, -4 + 2 * std::abs(uni(rng))) : 0.0; // a shared sample's view
        exact::Ray ray{point - 3 * view, view};
        exact::Hit hit{3, point, &prim, 0};
        ShadingUncertainty u;
        u.pointError = dp;
        u.normalError = dn;
        u.directionError = dd;
        Rgb nominal = tracer.respond(hit, ray, 1, 1, {}, clear, counters, scratch, &n, &u).local;
        Rgb bound = u.bound;
        if (!u.ok) continue;
        ++bounded; // near a terminator: no bound is claimed (the tracer then traces exactly)
        for (int k = 0; k < 20; ++k) {
            Vec3 p2 = point + dp * std::abs(uni(rng)) * randomUnit();
            Vec3 n2 = (n + dn * 0.5 * std::abs(uni(rng)) * randomUnit()).normalized();
            if ((n2 - n).norm() > dn) continue;
            Vec3 view2 = (view + dd * 0.5 * std::abs(uni(rng)) * randomUnit()).normalized();
            if ((view2 - view).norm() > dd || view2.dot(n2) >= 0) continue;
            exact::Hit h2{3, p2, &prim, 0};
            exact::Ray ray2{p2 - 3 * view2, view2};
            Rgb other = tracer.respond(h2, ray2, 1, 1, {}, clear, counters, scratch, &n2).local;
            for (int c = 0; c < 3; ++c) {
                CAPTURE(trial, dp, dn, c, nominal[c], other[c], bound[c]);
                REQUIRE(std::abs(other[c] - nominal[c]) <= bound[c] * (1 + 1e-9) + 1e-12);
            }
            ++checked;
        }
    }
    CHECK(checked > 1000);
    CHECK(bounded > 200);
}

TEST_CASE("pencil volumes: a ray set's cone and a shadow cone never miss an object a ray meets", "[pencil]") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    int meets = 0;
    for (int trial = 0; trial < 300; ++trial) {
        // A set of rays: origins in a small ball, directions within a few degrees.
        Vec3 centre(uni(rng), uni(rng), uni(rng));
        Vec3 axis = Vec3(uni(rng), uni(rng), 1.5).normalized();
        double spread = 0.05 * std::abs(uni(rng)), reach = 0.2 * std::abs(uni(rng));
        std::vector<exact::Ray> rays;
        for (int k = 0; k < 16; ++k)
            rays.push_back({centre + reach * Vec3(uni(rng), uni(rng), uni(rng)) / std::sqrt(3.0),
                            (axis + spread * Vec3(uni(rng), uni(rng), uni(rng))).normalized()});
        RayCone cone;
        REQUIRE(coneOfRays(rays, cone));
        for (int b = 0; b < 40; ++b) {
            Vec3 c = centre + 10 * axis * std::abs(uni(rng)) + 1.5 * Vec3(uni(rng), uni(rng), uni(rng));
            double r = 0.3 * std::abs(uni(rng));
            bool met = false;
            for (const auto& ray : rays) {
                double t = std::max(0.0, (c - ray.origin).dot(ray.direction));
                met = met || (ray.origin + t * ray.direction - c).norm() < r;
            }
            if (met) {
                ++meets;
                REQUIRE(cone.mayMeetBall(c, r));
            }
            // Shadow cone from a light to the rays' origins.
            Vec3 light = centre + Vec3(3, 8, -2);
            double ballRadius = 0;
            for (const auto& ray : rays) ballRadius = std::max(ballRadius, (ray.origin - centre).norm());
            RayCone shadow;
            REQUIRE(shadowCone(light, centre, ballRadius, shadow));
            bool blocks = false;
            for (const auto& ray : rays)
                for (int k = 0; k <= 50; ++k) blocks = blocks || (ray.origin + (light - ray.origin) * (k / 50.0) - c).norm() < r;
            if (blocks) CHECK(shadow.mayMeetBall(c, r));
        }
    }
    CHECK(meets > 100);
}

TEST_CASE("ray reach: no ray that meets an object within a depth is ruled out, and many that miss it are",
          "[pencil]") {
    // Objects whose balls are loose (CSG, boxes, tori, clipped and bounded ones), at the origin,
    // and rays from all around aimed near them, with depths that end before, inside and beyond.
    const char* objects[] = {
        "intersection { sphere { <0, 0, -0.7>, 1 } sphere { <0, 0, 0.7>, 1 } rotate <0, 30, 20> }",
        "difference { box { <-1, 0.01, -1>, <1, 2, 1> } cylinder { <0, 1, -2>, <0, 1, 2>, 0.6 } "
        "sphere { <0, 2, 0>, 0.8 } }",
        "merge { cylinder { <0, 0.01, 0>, <0, 2, 0>, 0.5 } sphere { <0, 2, 0>, 0.7 } }",
        "union { box { -0.5, 0.5 rotate <20, 40, 0> translate x } torus { 1, 0.2 rotate 45 * z } }",
        "intersection { plane { y, 0.3 } sphere { 0, 1 } box { -0.8, 0.8 rotate 10 * y } }",
        "intersection { sphere { 0, 1 } sphere { 0.9 * x, 0.5 inverse } cone { -y, 0.6, y, 0.3 } }",
        "sphere { 0, 1 clipped_by { plane { x, 0.2 } } }",
        "sphere { 0, 1 scale <2, 0.5, 1> bounded_by { box { <-2, -0.5, -1>, <2, 0.5, 0.2> } } }",
        "merge { sphere { -x, 0.6 } intersection { box { -0.4, 0.4 } sphere { 0.3 * y, 0.5 } } }",
        "disc { 0, y, 1, 0.3 rotate 30 * x }",
    };
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    for (const char* text : objects) {
        const Setup s = load(text);
        std::vector<exact::Ray> misses;
        const exact::Primitive* top = nullptr;
        int met = 0;
        for (int i = 0; i < 8000; ++i) {
            const Vec3 from = 4.0 * Vec3(uni(rng), uni(rng), uni(rng)).normalized();
            const Vec3 to = 1.6 * Vec3(uni(rng), uni(rng), uni(rng));
            const exact::Ray ray{from, (to - from).normalized()};
            const double far = 6.0 * std::abs(uni(rng));
            exact::Hit hit;
            if (!exactHit(s, ray, hit)) {
                misses.push_back(ray);
                continue;
            }
            top = hit.primitive->top;
            if (hit.depth > far) continue;
            ++met;
            INFO(text << ": ray " << i << " meets it at depth " << hit.depth << " <= " << far);
            REQUIRE(mayMeet(*top, ray, far));
        }
        REQUIRE(top);
        // Not a test that passes everything: many rays that miss the object are ruled out (all of
        // them beside a lens, 46 % beside a union of a box and a torus, whose box holds much more).
        std::size_t ruledOut = 0;
        for (const exact::Ray& ray : misses) ruledOut += !mayMeet(*top, ray, 10.0);
        INFO(text << ": " << met << " rays met it, " << ruledOut << " of the " << misses.size()
                  << " that miss it ruled out");
        CHECK(met > 300);
        CHECK(3 * ruledOut > misses.size());
    }
}

TEST_CASE("departure: a ray known to leave an intersection or difference never meets it again", "[pencil]") {
    // Rays from points on the object (its exact hits) and from anywhere around it, in every
    // direction: whenever leavesIntersection says a ray leaves, a search of the object alone
    // finds nothing along it; and it says so for most rays from the surface that do leave
    // (all but those leaving through a hole, which may cross it and meet the object again).
    struct Case {
        const char* text;
        double known; // the share of the leaving rays that must be known to leave
    };
    const Case objects[] = {
        {"intersection { sphere { <0, 0, -0.7>, 1 } sphere { <0, 0, 0.7>, 1 } rotate <0, 30, 20> }", 0.98},
        {"intersection { sphere { 0, 1 scale <1.5, 0.6, 1> rotate 20 * z } plane { y, 0.2 } sphere { x, 1.2 } }", 0.98},
        {"intersection { plane { x, 0.5 } plane { -x, 0.5 } plane { y, 0.5 } plane { -y, 0.5 } sphere { 0, 0.8 } }", 0.98},
        {"difference { box { <-1, 0.01, -1>, <1, 2, 1> } cylinder { <0, 1, -2>, <0, 1, 2>, 0.6 } "
         "sphere { <0, 2, 0>, 0.8 } rotate <10, 20, 0> translate -y }", 0.85},
        {"difference { sphere { 0, 1 } sphere { x, 0.5 } }", 0.93},
    };
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    auto unit = [&] {
        for (;;) {
            Vec3 v(uni(rng), uni(rng), uni(rng));
            if (v.squaredNorm() > 1e-4 && v.squaredNorm() <= 1.0) return Vec3(v.normalized());
        }
    };
    std::vector<exact::Hit> scratch;
    exact::RayCounters counters;
    for (const Case& c : objects) {
        const char* text = c.text;
        const Setup s = load(text);
        const exact::Primitive* object = nullptr;
        int leaving = 0, known = 0, starts = 0;
        for (int i = 0; i < 3000; ++i) {
            const Vec3 from = 4.0 * unit();
            exact::Hit hit;
            if (!exactHit(s, exact::Ray{from, (1.2 * uni(rng) * unit() - from).normalized()}, hit)) continue;
            object = hit.primitive->top;
            ++starts;
            const exact::Primitive* const only[] = {object};
            // From the hit, and from a point near the object, in random directions.
            const exact::Ray rays[] = {{hit.point, unit()}, {hit.point + 0.3 * unit(), unit()}};
            for (int k = 0; k < 2; ++k) {
                exact::Hit again;
                const bool meets = s.geometry->nearestAmong(only, rays[k], exact::kBoundHuge, false, again, scratch, counters);
                const bool leaves = leavesIntersection(*object, rays[k]);
                INFO(text << ": ray " << i << "." << k << " meets it again at depth " << again.depth);
                REQUIRE(!(leaves && meets));
                if (k == 0 && !meets) {
                    ++leaving;
                    known += leaves;
                }
            }
        }
        INFO(text << ": " << known << " of the " << leaving << " rays that leave the surface known to");
        CHECK(starts > 1000);
        CHECK(known > c.known * leaving);
    }
    // No piece to leave: a lens of a sphere and a cylinder left through the cylinder, a
    // union, a merge.
    for (const char* text : {"intersection { sphere { 0, 1.2 } cylinder { -y, y, 0.5 } }",
                             "union { sphere { 0, 1 } sphere { x, 0.5 } }",
                             "merge { sphere { 0, 1 } sphere { x, 0.5 } }"}) {
        const Setup s = load(text);
        exact::Hit hit;
        REQUIRE(exactHit(s, exact::Ray{Vec3(0, 0, -5), Vec3::UnitZ()}, hit));
        CHECK_FALSE(leavesIntersection(*hit.primitive->top, exact::Ray{hit.point, -Vec3::UnitZ()}));
        CHECK_FALSE(reachedFromOutside(*hit.primitive->top, hit, exact::Ray{Vec3(0, 0, -5), Vec3::UnitZ()}));
    }
}

TEST_CASE("departure: a lit point on the outside of a lens casts no shadow on it", "[pencil]") {
    // Rays from outside meet a lens from outside; shadow rays from those hits toward any light
    // above their tangent plane find nothing of it. Rays from inside it meet it from inside,
    // where their shadow rays toward the light behind do meet it.
    const Setup s = load("intersection { sphere { <0, 0, -0.7>, 1 } sphere { <0, 0, 0.7>, 1 } plane { y, 0.5 } "
                         "rotate <0, 30, 20> translate <1, 1, 0> }");
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    std::vector<exact::Hit> scratch;
    exact::RayCounters counters;
    int outside = 0, lit = 0, inside = 0;
    for (int i = 0; i < 4000; ++i) {
        const Vec3 from = Vec3(1, 1, 0) + 4.0 * Vec3(uni(rng), uni(rng), uni(rng)).normalized();
        const exact::Ray ray{from, (Vec3(1, 1, 0) + 0.8 * Vec3(uni(rng), uni(rng), uni(rng)) - from).normalized()};
        exact::Hit hit;
        if (!exactHit(s, ray, hit)) continue;
        const exact::Primitive& lens = *hit.primitive->top;
        REQUIRE(reachedFromOutside(lens, hit, ray));
        ++outside;
        const Vec3 n = exact::facingNormal(hit, ray);
        const Vec3 light = Vec3(uni(rng), uni(rng), uni(rng)).normalized();
        if (n.dot(light) < 0.05) continue;
        ++lit;
        const std::vector<const exact::Primitive*> only{&lens};
        INFO("hit " << i << " at " << hit.point.transpose() << ", light direction " << light.transpose());
        REQUIRE_FALSE(s.geometry->occluded(exact::Ray{hit.point, light}, exact::kBoundHuge, &only, scratch, counters));
        // From inside (the lens's middle) toward the same hit: met from inside.
        const exact::Ray back{Vec3(1, 1, 0), (hit.point - Vec3(1, 1, 0)).normalized()};
        exact::Hit within;
        if (exactHit(s, back, within)) {
            ++inside;
            CHECK_FALSE(reachedFromOutside(lens, within, back));
        }
    }
    CHECK(outside > 1500);
    CHECK(lit > 500);
    CHECK(inside > 500);
}

namespace {

// The hits of `object` that the exact shadow search counts from a point toward a light
// (ExactTracer::shadow: nearest hits beyond kSmallTolerance, short of the light by as much,
// each the start of the next search).
int shadowCrossings(const Setup& s, const exact::Primitive& object, const Vec3& from, const Vec3& light) {
    std::vector<exact::Hit> scratch;
    exact::RayCounters counters;
    const exact::Primitive* const only[] = {&object};
    exact::Ray shadow{from, (light - from).normalized()};
    double remaining = (light - from).norm();
    int crossings = 0;
    for (int k = 0; k < 4; ++k) {
        exact::Hit h;
        if (!s.geometry->nearestAmong(only, shadow, remaining, true, h, scratch, counters)) break;
        if (!(h.depth < remaining - exact::kSmallTolerance && h.depth > exact::kSmallTolerance)) break;
        ++crossings;
        remaining -= h.depth;
        shadow.origin = h.point;
    }
    return crossings;
}

} // namespace

TEST_CASE("departure: a shadow ray from inside a ball or lens known to cross it once does, as the shadow search "
          "counts",
          "[pencil]") {
    // Hits reached from inside (rays from points within the object) and lights all around,
    // inside it too, and near the tangent plane: wherever crossesOnce says the shadow ray
    // crosses the object once, a search of it alone finds exactly one hit between
    // kSmallTolerance and the light, and none from there on; and it says so for most lights
    // well beyond the object on the far side.
    struct Case {
        const char* text;
        double known; // the share of far lights that must be known (a lens's rims are left out)
    };
    const Case objects[] = {
        {"sphere { <0.3, 1, -0.2>, 1.1 }", 1.0},
        {"intersection { sphere { <0, 0, -0.7>, 1 } sphere { <0, 0, 0.7>, 1 } rotate <0, 30, 20> translate <0.3, 1, -0.2> }", 0.95},
        {"intersection { sphere { <0, 0, -0.3>, 1 } sphere { <0, 0, 0.4>, 0.8 } sphere { <0.5, 0, 0>, 0.9 } "
         "translate <0.3, 1, -0.2> }", 0.95},
    };
    std::mt19937 rng(29);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    std::vector<exact::Hit> scratch;
    exact::RayCounters counters;
    const Vec3 centre(0.3, 1, -0.2);
    for (const Case& c : objects) {
        const Setup s = load(c.text);
        int farSide = 0, known = 0, starts = 0;
        for (int i = 0; i < 16000; ++i) {
            const Vec3 from = centre + 0.6 * Vec3(uni(rng), uni(rng), uni(rng));
            exact::Hit hit;
            const exact::Ray ray{from, Vec3(uni(rng), uni(rng), uni(rng)).normalized()};
            if (!exactHit(s, ray, hit) || !hit.primitive->top->inside(from)) continue;
            const exact::Primitive& object = *hit.primitive->top;
            const exact::Primitive& piece = *hit.primitive;
            ++starts;
            // Every other light near the tangent plane of the piece, where the chord is short
            // (down to under kSmallTolerance, where the search finds no crossing at all).
            const Vec3 inward = (piece.centre - hit.point).normalized();
            const Vec3 tangent = perpendicular(inward);
            const Vec3 light =
                i % 2 ? Vec3(hit.point + 3.0 * (tangent + std::pow(10.0, -6.0 + 4.0 * std::abs(uni(rng))) * inward).normalized())
                      : Vec3(centre + (0.5 + 4.0 * std::abs(uni(rng))) * Vec3(uni(rng), uni(rng), uni(rng)).normalized());
            const bool once = crossesOnce(object, hit, 1e-14, light);
            const int crossings = shadowCrossings(s, object, hit.point, light);
            const Vec3 toLight = (light - hit.point).normalized();
            INFO(c.text << ": hit " << i << " at " << hit.point.transpose() << ", light at " << light.transpose());
            if (once) REQUIRE(crossings == 1);
            if ((light - centre).norm() > 2.5 && inward.dot(toLight) > 0.05) {
                ++farSide;
                known += once;
            }
        }
        INFO(c.text << ": " << known << " of " << farSide << " lights beyond the far side known, " << starts << " hits");
        CHECK(farSide > 300);
        CHECK(known >= c.known * farSide);
    }
    // Shadow rays that leave a lens through its rim, or next to it, where rounding decides
    // whether the search finds the exit at all: never said to cross once unless they do.
    {
        const Setup s = load("intersection { sphere { <0, 0, -0.7>, 1 } sphere { <0, 0, 0.7>, 1 } }");
        const double rim = std::sqrt(1.0 - 0.49);
        int rims = 0;
        for (int i = 0; i < 4000; ++i) {
            exact::Hit hit;
            const exact::Ray ray{0.3 * Vec3(uni(rng), uni(rng), 0.5 * uni(rng)), Vec3(uni(rng), uni(rng), uni(rng)).normalized()};
            if (!exactHit(s, ray, hit)) continue;
            const double phi = M_PI * uni(rng), lift = std::pow(10.0, -13.0 + 5.0 * std::abs(uni(rng))) * (i % 2 ? 1 : -1);
            const Vec3 edge(rim * std::cos(phi), rim * std::sin(phi), i % 3 ? lift : 0.0);
            if ((edge - hit.point).norm() < 0.1) continue;
            const Vec3 light = hit.point + 3.0 * (edge - hit.point).normalized();
            const int crossings = shadowCrossings(s, *hit.primitive->top, hit.point, light);
            ++rims;
            INFO("rim ray " << i << " from " << hit.point.transpose() << " toward " << edge.transpose());
            if (crossesOnce(*hit.primitive->top, hit, 1e-14, light)) REQUIRE(crossings == 1);
        }
        CHECK(rims > 1000);
    }
    // Neither a plain sphere nor an intersection of them: an inverted sphere, a clipped one, a
    // lens with a plane.
    for (const char* text : {"sphere { 0, 1 inverse }", "sphere { 0, 1 clipped_by { plane { y, 0.5 } } }",
                             "intersection { sphere { 0, 1 } plane { z, 0.5 } }"}) {
        const Setup t = load(text);
        exact::Hit hit;
        REQUIRE(exactHit(t, exact::Ray{Vec3(0, 0, 0), -Vec3::UnitZ()}, hit));
        CHECK_FALSE(crossesOnce(*hit.primitive->top, hit, 1e-15, Vec3(0, 0, 5)));
    }
}

namespace {

// A light around a sphere and a ball of shaded points somewhere along its shadow: in it, across
// its edge or in front of the sphere. `deep`: the cone from the light to the ball lies within
// 90 % of the sphere's angular radius and the ball beyond the sphere's centre by `beyond`.
struct BallNearSphere {
    Vec3 light, centre;
    double radius = 0;
    bool deep = false;
};

BallNearSphere ballNearSphere(const exact::Primitive& sphere, std::mt19937& rng, double beyond) {
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    BallNearSphere b;
    b.light = sphere.centre + (2.0 + 15.0 * std::abs(uni(rng))) * Vec3(uni(rng), uni(rng), uni(rng)).normalized();
    const Vec3 axis = (sphere.centre - b.light).normalized();
    const double dS = (sphere.centre - b.light).norm();
    const double off = 2.0 * uni(rng);
    b.centre = b.light + dS * (0.5 + 2.5 * std::abs(uni(rng))) * axis + off * perpendicular(axis);
    b.radius = 0.4 * std::abs(uni(rng)) + 1e-3;
    const double dB = (b.centre - b.light).norm();
    const double between = std::acos(std::clamp((b.centre - b.light).normalized().dot(axis), -1.0, 1.0));
    b.deep = dB - b.radius > dS + beyond + 0.01 && between + std::asin(b.radius / dB) < 0.9 * std::asin(sphere.radius / dS);
    return b;
}

// The object a ray meets first (required to meet one).
const exact::Primitive& objectAlong(const Setup& s, const exact::Ray& ray) {
    exact::Hit hit;
    REQUIRE(exactHit(s, ray, hit));
    return *hit.primitive;
}

// Over 3000 balls near `sphere` (ballNearSphere): how many a claim about the shadow rays of the
// ball holds for, and of the deep ones. From every ball it holds for, shadow rays from 20
// points of it (10 on its surface) toward the light must bear it out: `crossed` of their
// number of crossings of the sphere, as the shadow search counts them.
struct Claims {
    int said = 0, deep = 0, deepSaid = 0;
};

template <class Claim, class Crossed>
Claims checkClaims(const Setup& s, const exact::Primitive& sphere, unsigned seed, double beyond, Claim claim,
                   Crossed crossed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    Claims c;
    for (int i = 0; i < 3000; ++i) {
        const BallNearSphere b = ballNearSphere(sphere, rng, beyond);
        const bool holds = claim(b.light, b.centre, b.radius);
        c.said += holds;
        c.deep += b.deep;
        c.deepSaid += b.deep && holds;
        if (!holds) continue;
        for (int k = 0; k < 20; ++k) {
            const Vec3 u = Vec3(uni(rng), uni(rng), uni(rng)).normalized();
            const Vec3 point = b.centre + (k < 10 ? b.radius : b.radius * std::abs(uni(rng))) * u;
            INFO("light " << b.light.transpose() << ", ball " << b.centre.transpose() << " radius " << b.radius
                          << ", point " << point.transpose());
            REQUIRE(crossed(shadowCrossings(s, sphere, point, b.light)));
        }
    }
    return c;
}

} // namespace

TEST_CASE("pencil volumes: every shadow ray from a ball said to lie in a sphere's umbra meets the sphere", "[pencil]") {
    // Balls behind a sphere as seen from a light, some wholly in its shadow, some across its
    // edge, some in front of it: wherever inUmbra says so, shadow rays from points all through
    // the ball (its surface too) toward the light meet the sphere as the shadow search counts;
    // and it says so for most balls that lie well inside the umbra.
    const Setup s = load("sphere { <0, 1, 0>, 0.8 }");
    const exact::Primitive& sphere = objectAlong(s, exact::Ray{Vec3(0, 1, -5), Vec3::UnitZ()});
    const Claims c = checkClaims(
        s, sphere, 31, 0.0,
        [&](const Vec3& light, const Vec3& centre, double radius) { return inUmbra(light, centre, radius, sphere); },
        [](int crossings) { return crossings >= 1; });
    INFO(c.said << " balls said to be in the umbra, " << c.deepSaid << " of " << c.deep << " well inside it");
    CHECK(c.deep > 300);
    CHECK(c.deepSaid == c.deep);
    CHECK(c.said < 3000);
    // Not a plain sphere: none.
    const Setup clipped = load("sphere { <0, 1, 0>, 0.8 clipped_by { plane { y, 1.5 } } }");
    const exact::Primitive& piece = objectAlong(clipped, exact::Ray{Vec3(0, 1, -5), Vec3::UnitZ()});
    CHECK_FALSE(inUmbra(Vec3(0, 10, 0), Vec3(0, -2, 0), 0.1, piece));
}

TEST_CASE("pencil volumes: every shadow ray from a ball said to cross a glass sphere twice does", "[pencil]") {
    // Balls behind a sphere as seen from a light, in its shadow, across its edge and in front
    // of it: wherever crossesTwice says so, shadow rays from points all through the ball toward
    // the light cross the sphere exactly twice as the shadow search counts; and it says so for
    // most balls well inside the shadow, beyond the sphere.
    const Setup s = load("sphere { <0, 1, 0>, 0.8 }");
    const exact::Primitive& sphere = objectAlong(s, exact::Ray{Vec3(0, 1, -5), Vec3::UnitZ()});
    const Claims c = checkClaims(
        s, sphere, 37, sphere.radius,
        [&](const Vec3& light, const Vec3& centre, double radius) { return crossesTwice(light, centre, radius, sphere); },
        [](int crossings) { return crossings == 2; });
    INFO(c.said << " balls said to be crossed twice, " << c.deepSaid << " of " << c.deep << " well inside the shadow");
    CHECK(c.deep > 300);
    CHECK(c.deepSaid == c.deep);
    CHECK(c.said < 2500);
    // Rays that graze the sphere (passing it `off` from its centre), where the chord is short:
    // not said to cross twice; a little farther in, they are.
    const Vec3 light(0, 1, -10);
    auto beyond = [&](double off) { // 20 from the light along a ray passing `off` from the centre
        const double sine = off / 10.0;
        return Vec3(light + 20.0 * Vec3(sine, 0, std::sqrt(1.0 - sine * sine)));
    };
    for (double off : {0.799998, 0.8 - 1e-9}) CHECK_FALSE(crossesTwice(light, beyond(off), 1e-6, sphere));
    for (double off : {0.79, 0.7999}) CHECK(crossesTwice(light, beyond(off), 1e-6, sphere));
}

TEST_CASE("error through a negative reflection exponent: colour^(1/E) falls, its bound holds either way", "[pencil]") {
    // A floor reflecting a ball whose shading is shared with an error; the reflected colour
    // enters the floor's colour as c^(1/E) with E = -1. At a wide tolerance the error is kept
    // and carried through the power (a bound taken only on its rising side came out negative).
    const Scene scene = test::parseText(R"(global_settings { assumed_gamma 1.0 }
        camera { location <0, 1.5, -4> look_at <0, 0.5, 0> angle 45 }
        light_source { <-3, 3, -3> color rgb 1 }
        background { color rgb <0.3, 0.4, 0.5> }
        sphere { <0, 0.8, 0>, 0.8 pigment { color rgb <0.9, 0.7, 0.3> } finish { diffuse 0.8 phong 0.3 } }
        plane { y, 0 pigment { color rgb 0.3 } finish { reflection { 0.5 exponent -1 } } })")
                            .scene;
    RenderOptions o;
    o.width = 160;
    o.height = 120;
    o.threads = 1;
    o.tolerance = 16;
    RenderStats stats;
    const Framebuffer pencil = renderPencil(scene, o, &stats);
    const Framebuffer exact = renderExact(scene, o, nullptr);
    double worst = 0, largestBound = 0;
    for (std::size_t i = 0; i < pencil.rgb.size(); ++i) {
        const double d = std::abs(double(pencil.rgb[i]) - exact.rgb[i]);
        worst = std::max(worst, d / (pencil.error[i] + 1e-6 * std::abs(exact.rgb[i]) + 1e-9));
        largestBound = std::max(largestBound, double(pencil.error[i]));
    }
    CHECK(largestBound > 0); // approximations were kept
    CHECK(worst <= 1.0);
}

TEST_CASE("pencil volumes: the ball held by an intersection of spheres holds every hit on it", "[pencil]") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    int hits = 0;
    for (int k = 0; k < 40; ++k) {
        // Two overlapping spheres (thin lenses, thick ones, one nearly inside the other).
        const Vec3 c1(uni(rng), uni(rng), uni(rng));
        const double r1 = 0.5 + std::abs(uni(rng)), r2 = 0.5 + std::abs(uni(rng));
        const Vec3 c2 = c1 + (std::abs(r1 - r2) + (0.05 + 0.9 * std::abs(uni(rng))) * (r1 + r2 - std::abs(r1 - r2))) *
                                 Vec3(uni(rng), uni(rng), uni(rng)).normalized();
        std::ostringstream text;
        text.precision(17);
        text << "intersection { sphere { <" << c1.x() << ", " << c1.y() << ", " << c1.z() << ">, " << r1 << " } sphere { <"
             << c2.x() << ", " << c2.y() << ", " << c2.z() << ">, " << r2 << " } }";
        const Setup s = load(text.str());
        const exact::Primitive* lens = nullptr;
        for (int i = 0; i < 400; ++i) {
            const Vec3 from = c1 + 6.0 * Vec3(uni(rng), uni(rng), uni(rng)).normalized();
            const Vec3 to = 0.5 * (c1 + c2) + 0.8 * Vec3(uni(rng), uni(rng), uni(rng));
            exact::Hit hit;
            if (!exactHit(s, exact::Ray{from, (to - from).normalized()}, hit)) continue;
            lens = hit.primitive->top;
            ++hits;
            REQUIRE((hit.point - lens->ballCentre).norm() <= lens->ballRadius);
        }
        // Never looser than the ball around the box, and for a thin lens much tighter.
        if (lens) CHECK(lens->ballRadius <= 0.5 * (lens->bounds.max - lens->bounds.min).norm() + 1e-9);
    }
    CHECK(hits > 2000);
    const Setup thin = load("intersection { sphere { <0, 0, -0.7>, 1 } sphere { <0, 0, 0.7>, 1 } }");
    exact::Hit hit;
    REQUIRE(exactHit(thin, exact::Ray{Vec3(0, 0, -5), Vec3::UnitZ()}, hit));
    CHECK(hit.primitive->top->ballRadius == Approx(std::sqrt(1.0 - 0.49)).epsilon(1e-6)); // the rim's circle
}

TEST_CASE("stored error bounds: the float the image keeps is the least float at or above the bound", "[pencil]") {
    // Against libm's nextafter, which the bit step replaces, and against the bound itself.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> exponent(-60.0, 60.0), mantissa(1.0, 2.0);
    auto check = [](double bound) {
        const float stored = pencil::pencils::storedBound(bound);
        CHECK(static_cast<double>(stored) >= bound);
        const float nearest = static_cast<float>(bound);
        CHECK(stored == (nearest < bound ? std::nextafter(nearest, INFINITY) : nearest));
        // Least: the float below it is under the bound.
        CHECK(static_cast<double>(std::nextafter(stored, -INFINITY)) < bound);
    };
    for (int i = 0; i < 20000; ++i) check(mantissa(rng) * std::exp2(exponent(rng)));
    check(1.0);                   // a float: kept as it is
    check(0.1);                   // rounds down to nearest: one step up
    check(1e-50);                 // under the least subnormal: that subnormal
    check(std::nextafter(1.0, 2.0));
    CHECK(pencil::pencils::storedBound(0.0) == 0.0f);
    CHECK(pencil::pencils::storedBound(-1.0) == 0.0f);
    CHECK(std::isinf(pencil::pencils::storedBound(1e300))); // beyond the floats: infinity, still a bound
}
