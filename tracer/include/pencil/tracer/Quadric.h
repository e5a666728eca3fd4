#pragma once
// A surface F(x) = x^T A x + 2 b^T x + c = 0 in world space (pencil-math.md, "Exact curvature
// of quadrics"). Spheres, planes and POV-Ray quadrics stay quadrics under any affine transform,
// so we transform the coefficients exactly instead of approximating the surface.
#include "pencil/parser/Scene.h"

#include <Eigen/Core>
#include <optional>

namespace pencil {

struct Quadric {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Vec3 b = Vec3::Zero();
    double c = 0.0;

    // POV-Ray's quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }.
    static Quadric fromPovCoefficients(const double k[10]);
    static Quadric sphere(const Vec3& centre, double radius);
    static Quadric plane(const Vec3& normal, double distance);

    // The same surface after x = M y + t (substitute y = M^-1 (x - t)).
    Quadric transformed(const Transform& t) const;

    // The box holding the inside {F < epsilon} (and so the surface) where that is a bounded
    // solid, an ellipsoid (A positive definite, well conditioned); else nothing.
    bool insideBox(double epsilon, Vec3& lo, Vec3& hi) const;

    double value(const Vec3& x) const { return x.dot(A * x) + 2.0 * b.dot(x) + c; }
    Vec3 gradient(const Vec3& x) const { return 2.0 * (A * x + b); }
};

// The world-space quadric of an object's surface (the lateral surface for cylinders and
// cones), or nothing for boxes and CSG.
std::optional<Quadric> worldQuadric(const Object& object);

} // namespace pencil
