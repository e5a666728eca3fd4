// Exact renderer: intersections, camera and shading terms against hand-computed values.
#include "ExactTracer.h"
#include "SceneGeometry.h"

#include "TestScene.h"
#include "pencil/tracer/Render.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace pencil;
using namespace pencil::exact;

namespace {

std::vector<double> depths(const std::string& object, const Ray& ray) {
    auto p = test::parseText(object + "\n");
    SceneGeometry g(p.scene);
    std::vector<Hit> hits;
    RayCounters c;
    // Collect all hits along the ray by repeatedly asking for the nearest beyond the last.
    std::vector<double> out;
    Ray r = ray;
    double travelled = 0;
    for (int i = 0; i < 8; ++i) {
        Hit h;
        if (!g.nearest(r, kBoundHuge, false, h, hits, c)) break;
        travelled += h.depth;
        out.push_back(travelled);
        r.origin = h.point;
    }
    return out;
}

Ray axisRay(Vec3 o, Vec3 d) { return Ray{o, d.normalized()}; }

// One pixel at the image centre, rendered exactly.
Rgb centrePixel(const std::string& scene) {
    auto p = test::parseText(scene);
    RenderOptions o;
    o.width = o.height = 1;
    Framebuffer fb = renderExact(p.scene, o);
    return Rgb(fb.rgb[0], fb.rgb[1], fb.rgb[2]);
}

} // namespace

TEST_CASE("sphere intersections at hand-computed depths", "[tracer][intersection]") {
    auto d = depths("sphere { <0, 0, 5>, 1 }", axisRay(Vec3::Zero(), Vec3::UnitZ()));
    REQUIRE(d.size() == 2);
    CHECK(d[0] == Approx(4.0));
    CHECK(d[1] == Approx(6.0));
    // A non-uniformly scaled sphere (ellipsoid, object-space path): semi-axis 2 along z.
    auto e = depths("sphere { 0, 1 scale <1, 1, 2> translate z*10 }", axisRay(Vec3::Zero(), Vec3::UnitZ()));
    REQUIRE(e.size() == 2);
    CHECK(e[0] == Approx(8.0));
    CHECK(e[1] == Approx(12.0));
}

TEST_CASE("plane, box, cylinder, cone and quadric intersections", "[tracer][intersection]") {
    auto pl = depths("plane { y, -2 }", axisRay(Vec3::Zero(), Vec3(0, -1, 0)));
    REQUIRE(pl.size() == 1);
    CHECK(pl[0] == Approx(2.0));
    auto bx = depths("box { <-1, -1, 3>, <1, 1, 4> rotate z*45 }", axisRay(Vec3::Zero(), Vec3::UnitZ()));
    REQUIRE(bx.size() == 2);
    CHECK(bx[0] == Approx(3.0));
    CHECK(bx[1] == Approx(4.0));
    // Closed cylinder along x at z = 5, radius 1: the ray along z crosses the side twice.
    auto cy = depths("cylinder { <-3, 0, 5>, <3, 0, 5>, 1 }", axisRay(Vec3::Zero(), Vec3::UnitZ()));
    REQUIRE(cy.size() == 2);
    CHECK(cy[0] == Approx(4.0));
    CHECK(cy[1] == Approx(6.0));
    // Along its axis it meets the two caps.
    auto caps = depths("cylinder { <0, 0, 2>, <0, 0, 7>, 1 }", axisRay(Vec3::Zero(), Vec3::UnitZ()));
    REQUIRE(caps.size() == 2);
    CHECK(caps[0] == Approx(2.0));
    CHECK(caps[1] == Approx(7.0));
    auto open = depths("cylinder { <0, 0, 2>, <0, 0, 7>, 1 open }", axisRay(Vec3::Zero(), Vec3::UnitZ()));
    CHECK(open.empty());
    // Cone from radius 2 at z = 4 to radius 0 at z = 8, ray along y at z = 6: radius there is 1.
    auto cn = depths("cone { <0, 0, 4>, 2, <0, 0, 8>, 0 }", axisRay(Vec3(0, -5, 6), Vec3::UnitY()));
    REQUIRE(cn.size() == 2);
    CHECK(cn[0] == Approx(4.0));
    CHECK(cn[1] == Approx(6.0));
    // quadric x^2 + y^2 + z^2 - 4 = 0 (radius 2), translated to z = 10.
    auto q = depths("quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -4 translate z*10 }", axisRay(Vec3::Zero(), Vec3::UnitZ()));
    REQUIRE(q.size() == 2);
    CHECK(q[0] == Approx(8.0));
    CHECK(q[1] == Approx(12.0));
}

TEST_CASE("CSG keeps the right surfaces", "[tracer][intersection][csg]") {
    Ray r = axisRay(Vec3::Zero(), Vec3::UnitZ());
    // Two unit spheres at z = 5 and 6: the lens between them is 5..6.
    auto in = depths("intersection { sphere { <0, 0, 5>, 1 } sphere { <0, 0, 6>, 1 } }", r);
    REQUIRE(in.size() == 2);
    CHECK(in[0] == Approx(5.0));
    CHECK(in[1] == Approx(6.0));
    auto diff = depths("difference { sphere { <0, 0, 5>, 1 } sphere { <0, 0, 6>, 1 } }", r);
    REQUIRE(diff.size() == 2);
    CHECK(diff[0] == Approx(4.0));
    CHECK(diff[1] == Approx(5.0));
    auto merge = depths("merge { sphere { <0, 0, 5>, 1 } sphere { <0, 0, 6>, 1 } }", r);
    REQUIRE(merge.size() == 2);
    CHECK(merge[0] == Approx(4.0));
    CHECK(merge[1] == Approx(7.0));
    auto uni = depths("union { sphere { <0, 0, 5>, 1 } sphere { <0, 0, 6>, 1 } }", r);
    CHECK(uni.size() == 4);
    auto clipped = depths("sphere { <0, 0, 5>, 1 clipped_by { plane { z, 5 } } }", r);
    REQUIRE(clipped.size() == 1);
    CHECK(clipped[0] == Approx(4.0));
}

TEST_CASE("a union is split into the bounding hierarchy as POV-Ray links it", "[tracer][intersection][csg]") {
    // 400 small spheres in a row along x, in nested unions: a ray that meets one of them must
    // test a handful of objects, not all 400, and find the same hit as without splitting.
    std::string spheres;
    for (int i = 0; i < 400; ++i) spheres += "sphere { <" + std::to_string(i) + ", 0, 5>, 0.4 }\n";
    auto tests = [&](const std::string& scene, double& depth, bool& found) {
        auto p = test::parseText(scene);
        SceneGeometry g(p.scene);
        std::vector<Hit> scratch;
        RayCounters c;
        Hit h;
        found = g.nearest(axisRay(Vec3(123, 0, 0), Vec3::UnitZ()), kBoundHuge, false, h, scratch, c);
        depth = found ? h.depth : 0.0;
        return c.tests;
    };
    double dSplit, dWhole, dOff;
    bool fSplit, fWhole, fOff;
    const auto split = tests("union { union { " + spheres + " } }", dSplit, fSplit);
    // split_union off, or a bound, keeps the union whole: every child is tested.
    const auto whole = tests("union { " + spheres + " bounded_by { box { <-1, -1, 4>, <400, 1, 6> } } }", dWhole, fWhole);
    const auto off = tests("union { " + spheres + " split_union off }", dOff, fOff);
    REQUIRE(fSplit);
    REQUIRE(fWhole);
    REQUIRE(fOff);
    CHECK(dSplit == Approx(4.6));
    CHECK(dWhole == dSplit);
    CHECK(dOff == dSplit);
    CHECK(split < 10);
    CHECK(whole >= 400);
    CHECK(off >= 400);
}

TEST_CASE("camera rays pass through pixel centres", "[tracer][camera]") {
    // A 2x2 image: the top-left pixel centre is at x0 = -0.25, y0 = +0.25 of right/up.
    auto p = test::parseText("camera { location 0 direction z right x up y }\n"
                             "plane { z, 1 pigment { color rgb 1 } finish { ambient 1 diffuse 0 } }\n");
    RenderOptions o;
    o.width = o.height = 2;
    Framebuffer fb = renderExact(p.scene, o);
    for (float v : fb.rgb) CHECK(v == Approx(1.0)); // every ray meets the plane
    // A sphere of radius 0.1 at the top-left centre ray's hit point is seen only by that pixel.
    auto q = test::parseText("camera { location 0 direction z right x up y }\n"
                             "sphere { <-0.25, 0.25, 1>, 0.1 pigment { color rgb 1 } finish { ambient 1 diffuse 0 } }\n");
    Framebuffer fq = renderExact(q.scene, o);
    CHECK(fq.rgb[0] == Approx(1.0));
    CHECK(fq.rgb[3] == 0.0f);
    CHECK(fq.rgb[6] == 0.0f);
    CHECK(fq.rgb[9] == 0.0f);
}

TEST_CASE("ambient and emission", "[tracer][shading]") {
    Rgb c = centrePixel("camera { location -5*z look_at 0 }\n"
                        "sphere { 0, 1 pigment { color rgb <0.5, 1, 0.25> } finish { ambient 0.2 emission 0.1 diffuse 0 } }\n");
    CHECK(c[0] == Approx(0.5 * 0.3));
    CHECK(c[1] == Approx(1.0 * 0.3));
    CHECK(c[2] == Approx(0.25 * 0.3));
}

TEST_CASE("diffuse with brilliance follows |n.L|^brilliance", "[tracer][shading]") {
    // Light at 60 degrees from the normal of a plane facing the camera: n.L = 0.5.
    const char* scene = "camera { location <0, 0, -5> look_at 0 }\n"
                        "light_source { <0, 0, -10> color rgb 1 rotate x*60 }\n"
                        "plane { -z, 0 pigment { color rgb 1 } finish { ambient 0 diffuse 0.8 brilliance %s } }\n";
    char buf[512];
    std::snprintf(buf, sizeof buf, scene, "1");
    CHECK(centrePixel(buf)[0] == Approx(0.8 * 0.5).epsilon(1e-6)); // the framebuffer holds floats
    std::snprintf(buf, sizeof buf, scene, "2");
    CHECK(centrePixel(buf)[0] == Approx(0.8 * 0.25).epsilon(1e-6)); // the framebuffer holds floats
}

TEST_CASE("phong and specular highlights", "[tracer][shading]") {
    // Camera and light both straight in front of the plane: R.L = 1 and H.n = 1.
    const char* base = "camera { location <0, 0, -5> look_at 0 }\nlight_source { <0, 0, -50> color rgb 1 }\n";
    Rgb ph = centrePixel(std::string(base) + "plane { -z, 0 pigment { color rgb 0 } finish { ambient 0 diffuse 0 phong 0.7 } }\n");
    CHECK(ph[0] == Approx(0.7));
    Rgb sp = centrePixel(std::string(base) + "plane { -z, 0 pigment { color rgb 0 } finish { ambient 0 diffuse 0 specular 0.4 } }\n");
    CHECK(sp[0] == Approx(0.4));
}

TEST_CASE("shadows block diffuse light; filter and transmit let it through coloured", "[tracer][shading][shadow]") {
    const char* base = "camera { location <0, 0, -5> look_at 0 }\nlight_source { <0, 0, -50> color rgb 1 }\n"
                       "plane { -z, 0 pigment { color rgb 1 } finish { ambient 0 diffuse 1 } }\n";
    // An opaque blocker behind the camera (not seen, only casting its shadow).
    Rgb blocked = centrePixel(std::string(base) + "sphere { <0, 0, -20>, 1 }\n");
    CHECK(blocked[0] == 0.0);
    Rgb filtered = centrePixel(std::string(base) + "sphere { <0, 0, -20>, 1 pigment { color rgbf <1, 0.5, 0, 1> } }\n");
    // Two surfaces of the sphere, each multiplying by (r f + t) = (1, 0.5, 0).
    CHECK(filtered[0] == Approx(1.0));
    CHECK(filtered[1] == Approx(0.25));
    CHECK(filtered[2] == Approx(0.0));
}

TEST_CASE("plain reflection of the background", "[tracer][shading][reflection]") {
    Rgb c = centrePixel("camera { location <0, 0, -5> look_at 0 }\nbackground { color rgb <0.2, 0.4, 0.8> }\n"
                        "plane { -z, 0 pigment { color rgb 0 } finish { ambient 0 diffuse 0 reflection 0.5 } }\n");
    CHECK(c[0] == Approx(0.1));
    CHECK(c[1] == Approx(0.2));
    CHECK(c[2] == Approx(0.4));
}

TEST_CASE("checker pigment picks by the parity of floor sums", "[tracer][shading][pigment]") {
    Pigment p;
    p.kind = Pigment::Kind::Checker;
    p.checker[0] = Colour{1, 0, 0, 0, 0};
    p.checker[1] = Colour{0, 1, 0, 0, 0};
    CHECK(pigmentAt(p, Vec3(0.5, 0.5, 0.5)).red == 1);
    CHECK(pigmentAt(p, Vec3(1.5, 0.5, 0.5)).green == 1);
    CHECK(pigmentAt(p, Vec3(-0.5, 0.5, 0.5)).green == 1);
    CHECK(pigmentAt(p, Vec3(1.5, 1.5, 0.5)).red == 1);
}

TEST_CASE("the image does not depend on the thread count", "[tracer][threads]") {
    auto p = test::parseText("camera { location <0, 2, -6> look_at 0 }\nlight_source { <5, 9, -4> color rgb 1 }\n"
                             "plane { y, -1 pigment { checker color rgb 1, color rgb 0.2 } finish { reflection 0.2 } }\n"
                             "sphere { 0, 1 pigment { color rgbf <1, 1, 1, 0.9> } interior { ior 1.5 } }\n");
    RenderOptions o;
    o.width = 48;
    o.height = 36;
    o.threads = 1;
    Framebuffer one = renderExact(p.scene, o);
    o.threads = 2;
    Framebuffer two = renderExact(p.scene, o);
    CHECK(one.rgb == two.rgb);
}

TEST_CASE("a matte scene traces no reflection or refraction rays, even with glass declared", "[tracer][features]") {
    auto p = test::parseText("#declare Glass = material { texture { pigment { color rgbf <1, 1, 1, 0.9> } "
                             "finish { reflection 0.2 } } interior { ior 1.5 } }\n"
                             "camera { location <0, 1, -4> look_at 0 }\nlight_source { <3, 5, -3> color rgb 1 }\n"
                             "plane { y, -1 pigment { checker } }\nsphere { 0, 1 pigment { color rgb <1, 0, 0> } }\n");
    RenderOptions o;
    o.width = 32;
    o.height = 24;
    RenderStats stats;
    renderExact(p.scene, o, &stats);
    CHECK(stats.features.objects == 2);
    CHECK(stats.features.checkerSurfaces == 1);
    CHECK(stats.features.reflectiveSurfaces == 0);
    CHECK(stats.features.refractingSurfaces == 0);
    CHECK(stats.features.pointLights == 1);
    CHECK(stats.reflectionRays == 0);
    CHECK(stats.refractionRays == 0);
    CHECK(stats.cameraRays == 32 * 24);
    CHECK(stats.shadowRays > 0);
}

TEST_CASE("tracing on from a ray's nearest hit gives what tracing the ray gives", "[tracer]") {
    // traceFrom is trace() after its search: the same colour to the bit, for rays that meet
    // glass, mirrors, a checker floor and shadows, at several trace levels.
    auto p = test::parseText(R"(
        #version 3.7;
        global_settings { assumed_gamma 1.0 max_trace_level 6 }
        camera { location <0, 2, -6> look_at <0, 1, 0> }
        light_source { <-5, 8, -6> color rgb 1 }
        light_source { <4, 6, -2> color rgb 0.5 spotlight point_at <0, 1, 0> radius 15 falloff 25 }
        background { color rgb <0.5, 0.6, 0.8> }
        plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.1 } finish { reflection 0.1 } }
        sphere { <0, 1, 0>, 1 pigment { color rgbf <1, 1, 1, 0.9> } finish { phong 0.8 reflection 0.1 }
                 interior { ior 1.5 } }
        sphere { <2, 0.6, 1>, 0.6 pigment { color rgb <0.8, 0.2, 0.2> } finish { reflection 0.5 } }
        fog { distance 30 color rgb 0.7 }
    )");
    SceneGeometry g(p.scene);
    ExactTracer tracer(p.scene, g);
    std::vector<Hit> scratch;
    RayCounters counters;
    int hits = 0;
    for (int i = 0; i < 400; ++i) {
        const double x = -1.0 + 2.0 * (i % 20) / 19.0, y = -0.8 + 1.6 * (i / 20) / 19.0;
        const Ray ray{Vec3(0, 2, -6), Vec3(x, y - 0.1, 1).normalized()};
        for (int level : {0, 2}) {
            const Rgb traced = tracer.trace(ray, 1.0, level, {}, false, counters, scratch);
            Hit hit;
            if (!g.nearest(ray, kBoundHuge, false, hit, scratch, counters)) continue;
            ++hits;
            const Rgb on = tracer.traceFrom(hit, ray, 1.0, level, {}, false, counters, scratch);
            INFO("ray " << i << " at level " << level);
            CHECK((on == traced).all());
        }
    }
    CHECK(hits > 300);
}
