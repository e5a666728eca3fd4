// The first-order lighting model of a flat patch against the tracer's own shading: the
// residual must scale quadratically with the distance from the sample point and stay under the
// predicted bound, and the model must refuse where a light's gate could switch in its ball.
#include "ExactTracer.h"
#include "LinearLighting.h"
#include "TestScene.h"
#include "pencil/tracer/Render.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

using namespace pencil;
using namespace pencil::pencils;

namespace {

struct Patch {
    Scene scene;
    std::unique_ptr<exact::SceneGeometry> geometry;
    std::unique_ptr<exact::ExactTracer> tracer;
    const exact::Primitive* plane = nullptr;

    explicit Patch(const std::string& lights) {
        scene = test::parseText(lights + R"(
            plane { y, 0 pigment { rgb <0.8, 0.6, 0.4> } finish { ambient 0.1 diffuse 0.7 } })")
                    .scene;
        geometry = std::make_unique<exact::SceneGeometry>(scene);
        tracer = std::make_unique<exact::ExactTracer>(scene, *geometry);
        exact::Hit hit;
        REQUIRE(hitAt(Vec3(0, 0, 0), hit));
        plane = hit.primitive;
    }
    // The exact hit of a ray from above onto the floor point p.
    bool hitAt(const Vec3& p, exact::Hit& hit) const {
        const Vec3 eye(0.3, 4.0, -3.0);
        exact::Ray ray{eye, (p - eye).normalized()};
        std::vector<exact::Hit> scratch;
        exact::RayCounters counters;
        return geometry->nearest(ray, exact::kBoundHuge, false, hit, scratch, counters);
    }
    // The tracer's light at p (its shading less the ambient part, over the albedo): E(p).
    Rgb light(const Vec3& p, Vec3& at) const {
        exact::Hit hit;
        REQUIRE(hitAt(p, hit));
        at = hit.point;
        const Vec3 eye(0.3, 4.0, -3.0);
        exact::Ray ray{eye, (hit.point - eye).normalized()};
        exact::ShadowHints clear;
        clear.clearLights = ~std::uint64_t(0);
        exact::ShadowHints skip = clear;
        skip.skipLights = true;
        std::vector<exact::Hit> scratch;
        exact::RayCounters counters;
        const exact::SurfaceResponse full = tracer->respond(hit, ray, 1, 1, {}, clear, counters, scratch);
        const exact::SurfaceResponse ambient = tracer->respond(hit, ray, 1, 1, {}, skip, counters, scratch);
        return (full.local - ambient.local) / ambient.albedo;
    }
};

} // namespace

namespace {

// Linearises the patch's light about random points and walks away from each, halving the
// distance: returns the largest residual / bound seen, after checking every residual against
// its bound and that halving the distance divides the residual by about four.
double residualOverBound(const std::string& lights) {
    Patch patch(lights);
    const Vec3 normal = Vec3::UnitY();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    int quadratic = 0, ratios = 0;
    double worst = 0;
    for (int trial = 0; trial < 40; ++trial) {
        Vec3 p0;
        const Rgb e0 = patch.light(Vec3(0.8 * uni(rng), 0.0, 0.8 * uni(rng)), p0);
        const double radius = 0.3;
        LinearLighting model;
        REQUIRE(model.build(patch.scene.lights, 0, p0, normal, radius));
        Rgb bound;
        const Rgb at0 = model.at(p0, bound);
        for (int k = 0; k < 3; ++k) CHECK(std::abs(at0[k] - e0[k]) <= 1e-12 * std::abs(e0[k]) + 1e-15);
        const double angle = M_PI * uni(rng);
        const Vec3 u(std::cos(angle), 0.0, std::sin(angle));
        double previous = -1;
        for (double h = 0.28; h > 0.01; h *= 0.5) {
            Vec3 p;
            const Rgb exactE = patch.light(p0 + h * u, p);
            REQUIRE((p - p0).norm() <= radius);
            const Rgb modelE = model.at(p, bound);
            double residual = 0;
            for (int k = 0; k < 3; ++k) {
                const double r = std::abs(exactE[k] - modelE[k]);
                CAPTURE(trial, h, k, exactE[k], modelE[k], bound[k]);
                REQUIRE(r <= bound[k]);
                worst = std::max(worst, r / bound[k]);
                residual = std::max(residual, r);
            }
            // Halving the distance divides a second-order residual by about four (away from
            // the spline's knots, where the second derivative jumps, and above rounding).
            if (previous > 1e-9 && residual > 1e-11) {
                const double ratio = previous / residual;
                ++ratios;
                if (ratio > 3.0 && ratio < 5.0) ++quadratic;
                CHECK(ratio > 1.5);
            }
            previous = residual;
        }
    }
    CHECK(quadratic > ratios / 2);
    return worst;
}

} // namespace

TEST_CASE("linear lighting: the residual against the shading is second order and within the bound", "[pencil]") {
    SECTION("point and parallel lights: the bound is close") {
        const double worst = residualOverBound(R"(
            light_source { <-3, 5, -2> color rgb <1, 0.9, 0.8> }
            light_source { <2, 1.5, 4> color rgb 0.5 }
            light_source { <0, 10, 3> color rgb 0.3 parallel point_at <0, 0, 0> })");
        CHECK(worst > 0.25);
    }
    SECTION("a spotlight whose cone edge (the spline between radius and falloff) runs across the patch") {
        const double worst = residualOverBound(R"(
            light_source { <-3, 5, -2> color rgb <1, 0.9, 0.8> }
            light_source { <4, 6, 1> color rgb 0.7 spotlight point_at <0.5, 0, 0.5> radius 5 falloff 20 tightness 3 })");
        // The spline's second derivative is bounded by its largest over the patch's cosines.
        CHECK(worst > 0.05);
    }
}

TEST_CASE("linear lighting: refused where a light could switch off within the patch", "[pencil]") {
    const Vec3 normal = Vec3::UnitY();
    SECTION("a light grazing the plane") {
        Patch patch("light_source { <20, 0.05, 0> color rgb 1 }");
        CHECK_FALSE(LinearLighting().build(patch.scene.lights, 0, Vec3::Zero(), normal, 0.5));
        // Far from the grazing line the same light is modelled.
        CHECK(LinearLighting().build(patch.scene.lights, 0, Vec3(19.9, 0, 0), normal, 0.01));
    }
    SECTION("a spotlight's falloff edge") {
        Patch patch("light_source { <0, 5, 0> color rgb 1 spotlight point_at <0, 0, 0> radius 5 falloff 10 }");
        const double edge = 5.0 * std::tan(10.0 * M_PI / 180.0);
        CHECK_FALSE(LinearLighting().build(patch.scene.lights, 0, Vec3(edge, 0, 0), normal, 0.05));
        // Wholly outside the cone: nothing to model, exactly.
        LinearLighting outside;
        REQUIRE(outside.build(patch.scene.lights, 0, Vec3(3 * edge, 0, 0), normal, 0.05));
        Rgb bound;
        CHECK((outside.at(Vec3(3 * edge, 0, 0.01), bound) == 0.0).all());
    }
    SECTION("a light with distance fade") {
        Patch patch("light_source { <0, 5, 0> color rgb 1 fade_distance 3 fade_power 2 }");
        CHECK_FALSE(LinearLighting().build(patch.scene.lights, 0, Vec3::Zero(), normal, 0.05));
        // Unless it is culled for the patch.
        CHECK(LinearLighting().build(patch.scene.lights, 1, Vec3::Zero(), normal, 0.05));
    }
}

namespace {

// A reflecting checker floor seen from above under a point light and a spotlight, rendered in
// both modes; `extra` adds to the scene.
struct FloorRenders {
    Framebuffer pencil, exact;
    RenderStats pencilStats, exactStats;
    static constexpr const char* kPlane = R"(plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.15 scale 0.75 }
                    finish { ambient 0.08 diffuse 0.75 reflection 0.3 } })";
    explicit FloorRenders(const std::string& extra, int maxTrace = 5, const std::string& floor = kPlane) {
        const Scene scene = test::parseText("global_settings { assumed_gamma 1 max_trace_level " + std::to_string(maxTrace) +
                                            " }\n" + R"(
            camera { location <0, 3, -4> look_at <0, 0, 0.5> angle 50 }
            light_source { <-6, 9, -7> color rgb 0.9 }
            light_source { <5, 7, -3> color rgb <1, 0.95, 0.85> * 0.6
                           spotlight point_at <0, 0.8, 0> radius 18 falloff 30 tightness 5 }
            background { color rgb <0.55, 0.7, 0.9> }
            )" + floor + "\n" + extra)
                                .scene;
        RenderOptions o;
        o.width = 160; // pencils of 8x8 pixels: at this size most of the floor's are within the
        o.height = 120; // tolerance; larger pencils' quadratic bounds grow past it
        o.threads = 1;
        pencil = renderPencil(scene, o, &pencilStats);
        exact = renderExact(scene, o, &exactStats);
    }
    // The largest |pencil - exact| over the pencil's bound, after float storage (every channel
    // with a nonzero difference must have a bound holding it).
    double worstOverBound() const {
        double worst = 0;
        for (std::size_t i = 0; i < pencil.rgb.size(); ++i) {
            const double d = std::abs(double(pencil.rgb[i]) - exact.rgb[i]);
            const double allowed = pencil.error[i] + 1e-6 * std::abs(exact.rgb[i]) + 1e-9;
            worst = std::max(worst, d / allowed);
        }
        return worst;
    }
};

} // namespace

TEST_CASE("flat patches whose reflections meet nothing take their colour from the model, within its bound",
          "[pencil]") {
    const std::size_t pixels = 160 * 120;
    SECTION("an open floor: most rays send nothing on, and the reflected background is exact") {
        FloorRenders r("");
        CHECK(r.pencilStats.pencil.modelColouredRays > pixels / 2);
        CHECK(r.pencilStats.pencil.modelColouredRays == r.pencilStats.pencil.modelLitRays);
        // The reflections are still counted as sent, as exact tracing sends them.
        CHECK(r.pencilStats.reflectionRays == r.exactStats.reflectionRays);
        CHECK(r.worstOverBound() <= 1.0);
        // The model's bound is a prediction, not a blanket: the floor's error stays under the
        // tolerance but is not zero.
        double largest = 0;
        for (float e : r.pencil.error) largest = std::max(largest, double(e));
        CHECK(largest > 0);
    }
    SECTION("a ball over the floor: rays whose reflections may meet it are shaded the usual way") {
        FloorRenders open("");
        FloorRenders ball("sphere { <0, 0.8, 0.5>, 0.6 pigment { rgb <0.9, 0.2, 0.2> } }");
        CHECK(ball.pencilStats.pencil.modelColouredRays > 0);
        CHECK(ball.pencilStats.pencil.modelColouredRays < open.pencilStats.pencil.modelColouredRays);
        CHECK(ball.worstOverBound() <= 1.0);
    }
    SECTION("a fresnel floor: its reflectivity by the interior's ior, as respond takes it") {
        FloorRenders fresnel("", 5, R"(plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.15 scale 0.75 }
            finish { ambient 0.08 diffuse 0.75 reflection { 0.05, 0.6 fresnel } } interior { ior 1.6 } })");
        CHECK(fresnel.pencilStats.pencil.modelColouredRays > pixels / 2);
        CHECK(fresnel.worstOverBound() <= 1.0);
    }
    SECTION("past max_trace_level the reflections are cut off, as exact tracing cuts them") {
        FloorRenders r("", 1);
        CHECK(r.pencilStats.pencil.modelColouredRays > pixels / 2);
        CHECK(r.worstOverBound() <= 1.0);
    }
}
