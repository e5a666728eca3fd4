#pragma once
// Where a paraxial ray of a pencil meets the pencil's surface, from the system matrix of the
// axial ray, and how far that can be from the exact hit (pencil-math: "Where a paraxial ray
// hits" and "Error").
//
// The axial ray (origin o_a, direction a) meets the quadric F(x) = x^T A x + 2 b^T x + c at P.
// A paraxial ray is psi = (x, s) on the plane through o_a perpendicular to a; the system
// matrix T = Interface(P) * Transfer(z) carries it to P's reference plane, and its first
// tangent coordinate is stretched by 1/cos(theta): the hit is P + u1 t1 + u2 t2 with
// u = Theta^-1 x', the normal N + (Q u)_1 t1 + (Q u)_2 t2 (Q the curvature matrix).
//
// The error is bounded per ray, not estimated:
//  - the ray meets the tangent plane at p_T (closed form); |p_T - p_lin| holds the transfer's
//    third-order term and the second-order x*s terms of the tilt, evaluated exactly;
//  - from p_T the surface is reached after mu along the ray with 2 mu (g.d) + v^T A v = 0,
//    v = p_T - P + mu d, g = A P + b: so |mu| <= eps (V + |mu|)^2, eps = |A| / (2 |g.d|),
//    V = |p_T - P|, whose least solution mu* = 2 eps V^2 / (1 - 2 eps V + sqrt(1 - 4 eps V)) bounds
//    the sag (the A|x|^2 term);
//  - the unit normal field n(x) = (g + A (x - P)) / |.| moves by at most 2 |A| dp / G_min
//    between the predicted and the exact hit; the normalisation's second-order term is
//    |n(p_lin) - n_lin|, evaluated.
#include "SystemMatrix.h"
#include "Primitive.h"

namespace pencil::pencils {

struct ParaxialPrediction {
    Vec3 point, normal; // hit and unit normal facing the ray (as the shading uses it)
    double pointError = 0, normalError = 0;
};

class ParaxialSurface {
public:
    // The axial ray's hit on a sphere, ellipsoid, plane or quadric primitive (no clipping, not
    // in CSG), in a medium of index k. False where the model cannot be set up (grazing axial
    // ray, a singular point).
    bool build(const exact::Primitive& p, const exact::Ray& axial, const exact::Hit& hit, double k);

    // The prediction for one ray of the pencil. False where the linear model fails for it:
    // the second-order bound would not be small, the facing of the normal or the root the
    // exact tracer takes would be in doubt, or the hit lies within the depth tolerances.
    bool predict(const exact::Ray& ray, ParaxialPrediction& out) const;

    const SystemMatrix& system() const { return system_; }

private:
    Quadric q_;
    double normA_ = 0; // spectral norm of A
    Vec3 origin_, axis_, P_, g_;
    double G_ = 0, orientation_ = 1; // |g|; sign(g.a)
    Interface surface_;
    SystemMatrix system_;
};

// The world quadric of a primitive the paraxial model handles, or nothing.
std::optional<Quadric> paraxialQuadric(const exact::Primitive& p);

} // namespace pencil::pencils
