#include "TestScene.h"

#include <catch2/catch.hpp>

using namespace pencil;
using namespace pencil::test;

namespace {
Vec3 originOf(const std::string& mods) {
    auto p = parseText("sphere { 0, 1 " + mods + " }\n");
    return p.scene.objects.at(0)->transform.point(Vec3::Zero());
}
Vec3 apply(const std::string& mods, const Vec3& v) {
    auto p = parseText("sphere { 0, 1 " + mods + " }\n");
    return p.scene.objects.at(0)->transform.point(v);
}
} // namespace

TEST_CASE("transforms compose in the order written", "[transforms]") {
    CHECK(apply("rotate z*90 translate x", Vec3(1, 0, 0)).isApprox(Vec3(1, 1, 0)));
    CHECK(apply("translate x rotate z*90", Vec3(1, 0, 0)).isApprox(Vec3(0, 2, 0)));
    CHECK(apply("scale <2, 3, 4>", Vec3(1, 1, 1)).isApprox(Vec3(2, 3, 4)));
}

TEST_CASE("rotate turns about x, then y, then z", "[transforms]") {
    CHECK(apply("rotate <90, 0, 0>", Vec3(0, 1, 0)).isApprox(Vec3(0, 0, 1), 1e-12));
    CHECK(apply("rotate <0, 90, 0>", Vec3(0, 0, 1)).isApprox(Vec3(1, 0, 0), 1e-12));
    CHECK(apply("rotate <90, 90, 0>", Vec3(0, 1, 0)).isApprox(Vec3(1, 0, 0), 1e-12));
}

TEST_CASE("matrix uses POV-Ray's row-vector layout", "[transforms]") {
    const char* m = "matrix <1,2,3, 4,5,6, 7,8,10, 11,12,13>";
    CHECK(apply(m, Vec3(1, 0, 0)).isApprox(Vec3(12, 14, 16)));
    CHECK(apply(m, Vec3(0, 1, 0)).isApprox(Vec3(15, 17, 19)));
    CHECK(originOf(m).isApprox(Vec3(11, 12, 13)));
}

TEST_CASE("transform blocks, identifiers and inverse", "[transforms]") {
    auto p = parseText("#declare T = transform { rotate y*30 translate <1,2,3> }\n"
                       "sphere { 0, 1 transform T transform { T inverse } }\n");
    const Transform& t = p.scene.objects[0]->transform;
    CHECK(t.matrix.isApprox(Matrix4::Identity(), 1e-12));
    auto q = parseText("#declare T = transform { scale 2 rotate x*45 }\nsphere { 0, 1 transform T }\n");
    const Transform& u = q.scene.objects[0]->transform;
    CHECK((u.matrix * u.inverse).isApprox(Matrix4::Identity(), 1e-12));
}

TEST_CASE("object transforms move attached textures but not later ones", "[transforms][materials]") {
    auto p = parseText("sphere { 0, 1 pigment { checker } translate x }\nsphere { 0, 1 translate x pigment { checker } }\n");
    CHECK(p.scene.objects[0]->texture->pigment.transform.point(Vec3::Zero()).isApprox(Vec3(1, 0, 0)));
    CHECK(p.scene.objects[1]->texture->pigment.transform.isIdentity());
}

TEST_CASE("CSG transforms reach every child", "[transforms]") {
    auto p = parseText("union { sphere { 0, 1 } sphere { x, 1 } translate y }\n");
    for (const auto& c : p.scene.objects[0]->children) CHECK(c->transform.point(Vec3::Zero()).isApprox(Vec3(0, 1, 0)));
}

TEST_CASE("camera transforms apply after look_at", "[transforms][camera]") {
    auto p = parseText("camera { location <0,0,-5> look_at 0 rotate y*90 }\n");
    CHECK(p.scene.camera.position.isApprox(Vec3(-5, 0, 0), 1e-12));
    CHECK(p.scene.camera.direction.normalized().isApprox(Vec3(1, 0, 0), 1e-12));
}
