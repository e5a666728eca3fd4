#pragma once
// Pencil tracing's linear optics (Shinya, Takahashi, Naito 1987; the project's pencil-math notes).
// A paraxial ray near an axial ray is psi = (x, s) at a reference plane perpendicular to the
// axial ray: x its 2-D offset, s the projection of k * direction onto the plane (k the
// refractive index). Transfer, refraction and reflection act on psi by 4x4 system matrices.
#include "pencil/tracer/Quadric.h"

#include <Eigen/Dense>

namespace pencil::pencils {

using Vec2 = Eigen::Vector2d;
using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat2 = Eigen::Matrix2d;
using Mat4 = Eigen::Matrix4d;

using SystemMatrix = Mat4;

// A reference plane: through `point`, perpendicular to the unit `direction`, with the
// orthonormal basis (e1, e2) in which x and s are written; `k` is the refractive index there.
struct ReferencePlane {
    Vec3 point, direction, e1, e2;
    double k = 1.0;
};

// Transfer over distance z along the axial ray: x' = x + (z/k) s.
SystemMatrix transferMatrix(double z, double k);

// Re-expresses psi in another basis of the same plane (a rotation about the axial ray).
SystemMatrix basisChange(const ReferencePlane& from, const Vec3& toE1, const Vec3& toE2);

// What happens at one surface, in the frames of pencil-math: N oriented along the ray
// (cos = d.N > 0), e2 = normalize(d x N), e1 = e2 x d, tangent basis t1 = e2 x N, t2 = e2,
// outgoing frame e1' = e2 x d', e2' = e2.
struct Interface {
    Vec3 point, incident, outgoing, normal; // normal: N, along the incident ray
    Vec3 e1, e2, e1Out, t1, t2;
    double cosIn = 1, cosOut = 1; // d.N and d'.N (signed: negative after reflection)
    double k = 1, kOut = 1;
    Mat2 Q = Mat2::Zero();        // curvature matrix of N in (t1, t2)
    bool totalInternalReflection = false;
};

// The shape operator of the unit normal along the ray, Q_ij = t_i . dN/du_j, in closed form
// from the quadric: W_ij = t_i^T A t_j / |A x + b|, Q = sign(g.d) W (pencil-math, "Exact
// curvature of quadrics").
Mat2 curvatureMatrix(const Quadric& surface, const Vec3& x, const Vec3& t1, const Vec3& t2, const Vec3& incident);

// The interface for refraction from index k into kOut (Snell), or for reflection
// (reflect = true, kOut = k). At normal incidence e2 is any unit vector perpendicular to the ray.
// The point must be a regular point of the surface (|A x + b| > 0; not a cone's apex).
Interface makeInterface(const Quadric& surface, const Vec3& point, const Vec3& incident, double k, double kOut,
                        bool reflect);

// T = [[Theta' Theta^-1, 0], [h Theta'^-1 Q Theta^-1, Theta'^-1 Theta]], h = k' cos' - k cos.
SystemMatrix interfaceMatrix(const Interface& i);

// The astigmatic focal distances after the last surface of a pencil from a point source with
// accumulated T = [[A, B], [C, D]]: the real roots of det(B + z D / k') = 0 (z = -k' eig(D^-1 B)
// where D is invertible), ascending. `count` (if given) receives how many exist, 0 to 2: a
// pencil that leaves collimated along a principal direction (det D = 0) has no focus there, and
// a complex pair none; the missing entries are 0. Never NaN or infinite, even for a singular D.
Vec2 focalDistances(const SystemMatrix& t, double kOut, int* count = nullptr);

} // namespace pencil::pencils
