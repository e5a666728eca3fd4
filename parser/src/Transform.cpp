// Affine transforms with POV-Ray's conventions. POV-Ray multiplies row vectors (p' = p M);
// we store the transpose so that p' = M p, and keep the exact inverse alongside.
#include "pencil/parser/Scene.h"

#include <Eigen/Geometry>
#include <cmath>

namespace pencil {

Transform Transform::translation(const Vec3& t) {
    Transform r;
    r.matrix.block<3, 1>(0, 3) = t;
    r.inverse.block<3, 1>(0, 3) = -t;
    return r;
}

Transform Transform::scaling(const Vec3& s) {
    Transform r;
    for (int i = 0; i < 3; ++i) {
        r.matrix(i, i) = s[i];
        r.inverse(i, i) = 1.0 / s[i];
    }
    return r;
}

namespace {
// Rotation by `radians` about one axis; x' = x cos - y sin, y' = x sin + y cos for the z axis
// (POV-Ray's matrices, transposed to column form).
Matrix4 axisMatrix(int axis, double radians) {
    Matrix4 m = Matrix4::Identity();
    double c = std::cos(radians), s = std::sin(radians);
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    m(i, i) = c;
    m(j, j) = c;
    m(i, j) = -s;
    m(j, i) = s;
    return m;
}
} // namespace

Transform Transform::rotation(const Vec3& degrees) {
    Transform r;
    for (int axis = 0; axis < 3; ++axis) {
        if (degrees[axis] == 0.0) continue;
        double a = degrees[axis] * M_PI / 180.0;
        r.matrix = axisMatrix(axis, a) * r.matrix;
        r.inverse = r.inverse * axisMatrix(axis, -a);
    }
    return r;
}

Transform Transform::axisRotation(const Vec3& axis, double degrees) {
    Vec3 n = axis.normalized();
    double a = degrees * M_PI / 180.0;
    Transform r;
    r.matrix.block<3, 3>(0, 0) = Eigen::AngleAxisd(a, n).toRotationMatrix();
    r.inverse.block<3, 3>(0, 0) = r.matrix.block<3, 3>(0, 0).transpose();
    return r;
}

Transform Transform::fromPovMatrix(const double m[12]) {
    Transform r;
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 3; ++col) r.matrix(col, row) = m[row * 3 + col];
    r.inverse = r.matrix.inverse();
    return r;
}

Transform Transform::then(const Transform& next) const {
    return Transform{next.matrix * matrix, inverse * next.inverse};
}

Vec3 Transform::point(const Vec3& p) const {
    return matrix.block<3, 3>(0, 0) * p + matrix.block<3, 1>(0, 3);
}

Vec3 Transform::vector(const Vec3& v) const { return matrix.block<3, 3>(0, 0) * v; }

bool Pigment::hasTransparency() const {
    auto clear = [](const Colour& c) { return c.filter != 0.0 || c.transmit != 0.0; };
    if (kind == Kind::Solid) return clear(colour);
    if (map.empty()) return clear(checker[0]) || clear(checker[1]);
    for (const BlendEntry& e : map)
        if (e.pigment ? e.pigment->hasTransparency() : clear(e.colour)) return true;
    return false;
}

bool Texture::opaque() const {
    if (!pigment.hasTransparency()) return true;
    for (const TextureLayer& l : below)
        if (!l.pigment.hasTransparency()) return true;
    return false;
}

bool Texture::perturbed() const {
    if (normal) return true;
    for (const TextureLayer& l : below)
        if (l.normal) return true;
    return false;
}

const char* keywordOf(ObjectKind kind) {
    switch (kind) {
    case ObjectKind::Sphere: return "sphere";
    case ObjectKind::Plane: return "plane";
    case ObjectKind::Box: return "box";
    case ObjectKind::Cylinder: return "cylinder";
    case ObjectKind::Torus: return "torus";
    case ObjectKind::Text: return "text";
    case ObjectKind::Disc: return "disc";
    case ObjectKind::Poly: return "poly";
    case ObjectKind::Cone: return "cone";
    case ObjectKind::Quadric: return "quadric";
    case ObjectKind::Union: return "union";
    case ObjectKind::Merge: return "merge";
    case ObjectKind::Intersection: return "intersection";
    case ObjectKind::Difference: return "difference";
    }
    return "?";
}

Transform Transform::frame(const Vec3& origin, const Vec3& axis, double radius, double length) {
    Vec3 a = axis.normalized();
    Vec3 helper = std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    Vec3 u = a.cross(helper).normalized();
    Vec3 v = a.cross(u);
    Transform t;
    t.matrix.block<3, 1>(0, 0) = u * radius;
    t.matrix.block<3, 1>(0, 1) = v * radius;
    t.matrix.block<3, 1>(0, 2) = a * length;
    t.matrix.block<3, 1>(0, 3) = origin;
    t.inverse = t.matrix.inverse();
    return t;
}

// Any frame with z along the normal serves: the annulus is symmetric about it.
Transform DiscShape::frame() const { return Transform::frame(centre, normal, 1.0, 1.0); }

} // namespace pencil
