#include "TestScene.h"

#include <catch2/catch.hpp>

using namespace pencil;
using namespace pencil::test;

namespace {
const Object& only(const Scene& s) {
    REQUIRE(s.objects.size() == 1);
    return *s.objects[0];
}
} // namespace

TEST_CASE("POV-Ray 3.7 defaults: black pigment, default finish and interior", "[scene][defaults]") {
    auto p = parseText("sphere { 0, 1 }\n");
    const Object& o = only(p.scene);
    const Finish& f = o.texture->finish;
    CHECK(o.texture->pigment.kind == Pigment::Kind::Solid);
    CHECK(o.texture->pigment.colour.red == 0);
    CHECK(f.ambient.isApprox(Rgb::Constant(0.1)));
    CHECK(f.diffuse == 0.6);
    CHECK(f.brilliance == 1);
    CHECK(f.phong == 0);
    CHECK(f.phongSize == 40);
    CHECK(f.specular == 0);
    CHECK(f.roughness == 0.05);
    CHECK(f.metallic == 0);
    CHECK(f.reflectionMax.isZero());
    CHECK(o.interior->ior == 1);
    CHECK(p.scene.settings.maxTraceLevel == 5);
    CHECK(p.scene.settings.adcBailout == Approx(1.0 / 255));
    CHECK(p.scene.settings.ambientLight.isApprox(Rgb::Ones()));
}

TEST_CASE("default camera and light_source modifiers", "[scene][defaults]") {
    auto p = parseText("light_source { <1,2,3> color rgb 1 spotlight point_at <0,0,0> }\n");
    CHECK(p.scene.camera.right.isApprox(Vec3(1.33, 0, 0)));
    CHECK(p.scene.camera.direction.isApprox(Vec3(0, 0, 1)));
    REQUIRE(p.scene.lights.size() == 1);
    const LightSource& l = p.scene.lights[0];
    CHECK(l.spotlight);
    CHECK(l.radius == 30);
    CHECK(l.falloff == 45);
    CHECK(l.tightness == 0);
    CHECK(l.position.isApprox(Vec3(1, 2, 3)));
}

TEST_CASE("camera look_at follows POV-Ray's rules", "[scene][camera]") {
    auto p = parseText("camera { location <0, 0, -5> look_at <0, 0, 0> angle 90 }\n");
    const Camera& c = p.scene.camera;
    CHECK(c.position.isApprox(Vec3(0, 0, -5)));
    // angle 90: |direction| = |right| / (2 tan 45) = 0.665
    CHECK(c.direction.isApprox(Vec3(0, 0, 0.665)));
    CHECK(c.up.isApprox(Vec3(0, 1, 0)));
    CHECK(c.right.isApprox(Vec3(1.33, 0, 0)));
    auto q = parseText("camera { location <0, 5, 0> look_at <0, 0, 0> sky z }\n");
    CHECK(q.scene.camera.direction.isApprox(Vec3(0, -1, 0)));
    CHECK(q.scene.camera.up.norm() == Approx(1));
}

TEST_CASE("texture inheritance in CSG and pigment-only modifiers", "[scene][materials]") {
    auto p = parseText("union { sphere { 0, 1 } sphere { x, 1 pigment { color rgb <0,1,0> } } "
                       "pigment { color rgb <1,0,0> } }\n");
    const Object& u = only(p.scene);
    REQUIRE(u.children.size() == 2);
    CHECK(u.children[0]->texture->pigment.colour.red == 1); // inherited from the union
    CHECK(u.children[1]->texture->pigment.colour.green == 1);
}

TEST_CASE("finish, reflection block, interior and checker pigments", "[scene][materials]") {
    auto p = parseText("sphere { 0, 1 pigment { checker color rgb 1, color rgb 0 scale 2 } "
                       "finish { phong 0.5 reflection { 0.1, 0.9 fresnel falloff 2 metallic } metallic } "
                       "interior { ior 1.5 fade_distance 2 fade_power 1001 } }\n");
    const Object& o = only(p.scene);
    CHECK(o.texture->pigment.kind == Pigment::Kind::Checker);
    CHECK(o.texture->pigment.checker[0].red == 1);
    CHECK(o.texture->pigment.transform.matrix(0, 0) == 2);
    const Finish& f = o.texture->finish;
    CHECK(f.phong == 0.5);
    CHECK(f.reflectionMin.isApprox(Rgb::Constant(0.1)));
    CHECK(f.reflectionMax.isApprox(Rgb::Constant(0.9)));
    CHECK(f.fresnel);
    CHECK(f.reflectionFalloff == 2);
    CHECK(f.reflectionMetallic == 1);
    CHECK(f.metallic == 1);
    CHECK(o.interior->ior == 1.5);
    CHECK(o.interior->fadePower == 1001);
}

TEST_CASE("every object type parses with its parameters", "[scene][objects]") {
    auto p = parseText("sphere { <1,2,3>, 4 }\nplane { y, -1 }\nbox { -1, 1 }\ncylinder { 0, y, 0.5 open }\n"
                       "cone { 0, 1, y, 0 }\nquadric { <1,1,1>, <0,0,0>, <0,0,0>, -1 }\n"
                       "difference { sphere { 0, 1 } box { 0, 2 } }\nintersection { sphere { 0, 1 } sphere { x, 1 } }\n"
                       "merge { sphere { 0, 1 } sphere { x, 1 } }\n");
    REQUIRE(p.scene.objects.size() == 9);
    CHECK(std::get<SphereShape>(p.scene.objects[0]->shape).radius == 4);
    CHECK(std::get<PlaneShape>(p.scene.objects[1]->shape).distance == -1);
    CHECK(std::get<BoxShape>(p.scene.objects[2]->shape).corner1.isApprox(Vec3(-1, -1, -1)));
    CHECK(std::get<CylinderShape>(p.scene.objects[3]->shape).open);
    CHECK(std::get<ConeShape>(p.scene.objects[4]->shape).baseRadius == 1);
    CHECK(std::get<QuadricShape>(p.scene.objects[5]->shape).coefficients[9] == -1);
    CHECK(p.scene.objects[6]->kind == ObjectKind::Difference);
    CHECK(p.scene.objects[7]->children.size() == 2);
    CHECK(p.scene.objects[8]->kind == ObjectKind::Merge);
}

TEST_CASE("object modifiers: inverse, hollow, no_shadow, clipped_by", "[scene][objects]") {
    auto p = parseText("#declare S = sphere { 0, 1 }\nobject { S inverse hollow no_shadow clipped_by { plane { y, 0 } } }\n");
    const Object& o = only(p.scene);
    CHECK(o.inverse);
    CHECK(o.hollow);
    CHECK(o.noShadow);
    REQUIRE(o.clippedBy.size() == 1);
    CHECK(o.clippedBy[0]->kind == ObjectKind::Plane);
}

TEST_CASE("global settings and background", "[scene]") {
    auto p = parseText("global_settings { assumed_gamma 1.0 max_trace_level 10 adc_bailout 0.01 ambient_light 2 }\n"
                       "background { color rgb <0.1, 0.2, 0.3> }\n");
    CHECK(*p.scene.settings.assumedGamma == 1.0);
    CHECK(p.scene.settings.maxTraceLevel == 10);
    CHECK(p.scene.settings.adcBailout == 0.01);
    CHECK(p.scene.settings.ambientLight.isApprox(Rgb::Constant(2)));
    CHECK(p.scene.settings.background.blue == 0.3);
}

TEST_CASE("unsupported features are errors unless skipped", "[scene][unsupported]") {
    CHECK(errorOf("#version 3.7;\nlathe { linear_spline 2, <0, 0>, <1, 1> }\n").find("test.pov:2:1: error: unsupported feature 'lathe'") == 0);
    CHECK(errorOf("#version 3.7;\nsphere { 0, 1 normal { facets 0.5 } }\n")
              .find("test.pov:2:24: error: unsupported feature 'facets in a normal'") == 0);
    ParseOptions skip;
    skip.skipUnsupported = true;
    auto p = parseText("lathe { linear_spline 2, <0, 0>, <1, 1> }\nsphere { 0, 1 normal { facets 0.5 } }\n", skip);
    CHECK(p.scene.objects.size() == 1);
    CHECK(p.output.find("warning: unsupported feature 'lathe' left out") != std::string::npos);
}

TEST_CASE("a declared material with an unsupported feature fails only where used", "[scene][unsupported]") {
    CHECK(errorOf("#version 3.7;\n#declare I = interior { ior 1.5 dispersion 1.02 }\nsphere { 0, 1 }\n").empty());
    CHECK(errorOf("#version 3.7;\n#declare I = interior { ior 1.5 dispersion 1.02 }\nsphere { 0, 1 interior { I } }\n")
              .find("unsupported feature 'dispersion in an interior'") != std::string::npos);
}

TEST_CASE("the header comment gives the intended image size", "[scene]") {
    std::ostringstream quiet;
    ParseOptions o;
    o.messages = &quiet;
    auto s = parseSceneText("// -w640 -h480\nsphere { 0, 1 }\n", "h.pov", o);
    CHECK(*s.headerWidth == 640);
    CHECK(*s.headerHeight == 480);
}
