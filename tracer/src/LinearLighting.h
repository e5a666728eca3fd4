#pragma once
// The light a flat patch receives, to first order with a bounded remainder: the interpolation
// of the seed paper (section 3(3)) applied where it pays most, the lighting, while each ray's
// pigment and finish stay its own. For a diffuse finish (brilliance 1, no highlights) the lit
// part of POV-Ray's shading is albedo * E(P), with
//     E(P) = sum over lights of colour_l * A_l(P) * (N . L_l(P)),
// A_l the spotlight factor, L_l the unit vector to the light, N the patch's constant normal.
// E is linearised at a sample point P0: E(P) ~ E(P0) + J (P - P0), and Taylor's theorem bounds
// the remainder by 1/2 |P - P0|^2 sup |Hessian E| over a ball around P0 that holds every point
// asked about. The Hessian is bounded term by term (pencil-math: second-order terms):
//     on the plane N.L = h/d (h the light's height over it, d its distance), so
//     |grad (N.L)| <= h/d^2, |Hess (N.L)| <= 2h/d^3; the spot cosine c = S . (P - X)/d has
//     |grad c| <= 1/d, |Hess c| <= 3/d^2 (derivatives of a unit vector field);
//     A = c^t s(c), s the cubic spline between the falloff and radius cosines, whose first and
//     second derivatives are bounded over the cosine's interval on the ball;
//     |Hess (A g)| <= A |Hess g| + g |Hess A| + 2 |grad A| |grad g|.
// Where a light's on/off gates (N.L under epsilon, the attenuated colour under epsilon) could
// switch within the ball, or a term has no bound here (distance fade), the model is refused and
// the caller shades exactly.
#include "pencil/parser/Scene.h"

#include <cstdint>
#include <vector>

namespace pencil::pencils {

class LinearLighting {
public:
    // The model at p0 with the facing normal n, for every light but those with bit i of
    // `culled` (i < 64: known to give nothing there), valid for points of the plane through p0
    // normal to n within `radius` of p0.
    bool build(const std::vector<LightSource>& lights, std::uint64_t culled, const Vec3& p0, const Vec3& n,
               double radius);
    // E at p (within the radius of p0); `bound` gets |E_exact(p) - returned| per channel.
    Rgb at(const Vec3& p, Rgb& bound) const {
        const Vec3 d = p - p0_;
        const Rgb linear = (jacobian_ * d).array();
        Rgb e = e0_ + linear;
        bound = halfHessian_ * d.squaredNorm() + 1e-12 * (e0_.abs() + linear.abs()) + 1e-15;
        return e;
    }

private:
    Vec3 p0_ = Vec3::Zero();
    Rgb e0_ = Rgb::Zero();
    Eigen::Matrix3d jacobian_ = Eigen::Matrix3d::Zero(); // row k: grad of channel k
    Rgb halfHessian_ = Rgb::Zero();                      // 1/2 sup |Hess E_k| over the ball
};

} // namespace pencil::pencils
