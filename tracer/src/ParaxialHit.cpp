#include "ParaxialHit.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace pencil::pencils {

std::optional<Quadric> paraxialQuadric(const exact::Primitive& p) {
    using exact::PrimitiveKind;
    if (!p.unrestricted()) return std::nullopt;
    switch (p.kind) {
    case PrimitiveKind::Sphere: return Quadric::sphere(p.centre, p.radius);
    case PrimitiveKind::Ellipsoid: return Quadric::sphere(p.centre, p.radius).transformed(p.transform);
    case PrimitiveKind::Plane: return Quadric::plane(p.normal, -p.planeD);
    case PrimitiveKind::Quadric: return p.quadric;
    default: return std::nullopt;
    }
}

bool ParaxialSurface::build(const exact::Primitive& p, const exact::Ray& axial, const exact::Hit& hit, double k) {
    auto q = paraxialQuadric(p);
    if (!q) return false;
    q_ = *q;
    // Scale-free: the tests below compare lengths, so normalise F by |A| + |b| to keep it O(1).
    normA_ = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(q_.A, Eigen::EigenvaluesOnly).eigenvalues().cwiseAbs().maxCoeff();
    origin_ = axial.origin;
    axis_ = axial.direction;
    P_ = hit.point;
    g_ = q_.A * P_ + q_.b;
    G_ = g_.norm();
    if (!(G_ > 0) || !std::isfinite(G_)) return false;
    orientation_ = g_.dot(axis_) >= 0 ? 1.0 : -1.0;
    if (std::abs(g_.dot(axis_)) < 1e-3 * G_) return false; // grazing: the model degenerates
    surface_ = makeInterface(q_, P_, axis_, k, k, false);
    double z = (P_ - origin_).dot(axis_);
    system_ = interfaceMatrix(surface_) * transferMatrix(z, k);
    return std::isfinite(system_.sum());
}

bool ParaxialSurface::predict(const exact::Ray& ray, ParaxialPrediction& out) const {
    const Vec3& d = ray.direction;
    const Interface& f = surface_;
    double da = d.dot(axis_);
    if (da < 0.5) return false;
    // psi on the plane through the axial origin perpendicular to the axis.
    Vec3 off = ray.origin - origin_;
    Vec3 x0 = off - (off.dot(axis_) / da) * d;
    Vec4 psi(x0.dot(f.e1), x0.dot(f.e2), f.k * d.dot(f.e1), f.k * d.dot(f.e2));
    // Only the position rows of T psi are needed at the last surface.
    Vec2 image = system_.topRows<2>() * psi;
    // Tangent coordinates (Theta^-1) and the linear hit and normal.
    Vec2 u(image[0] / f.cosIn, image[1]);
    Vec3 pLin = P_ + u[0] * f.t1 + u[1] * f.t2;
    Vec2 qu = f.Q * u;
    Vec3 nLin = (f.normal + qu[0] * f.t1 + qu[1] * f.t2).normalized();

    // The exact ray on the tangent plane, and the sag bound.
    double nd = f.normal.dot(d);
    if (nd < 1e-3) return false;
    double lambda = f.normal.dot(P_ - ray.origin) / nd;
    Vec3 pT = ray.origin + lambda * d;
    double V = (pT - P_).norm();
    double gd = std::abs(g_.dot(d));
    double eps = normA_ / (2.0 * gd);
    double muStar = 0.0;
    if (eps > 0.0) {
        double e = eps * V;
        if (4.0 * e >= 0.5) return false;
        muStar = 2.0 * eps * V * V / (1.0 - 2.0 * e + std::sqrt(1.0 - 4.0 * e));
    }
    // Rounding: a few ulps of the coordinates involved.
    double rounding = 1e-13 * (P_.norm() + ray.origin.norm() + std::abs(lambda) + 1.0);
    double dp = (pT - pLin).norm() + muStar + rounding;

    // The exact tracer takes the nearest root at depth >= MIN_ISECT_DEPTH: ours must be it.
    double depth = lambda; // within muStar of the true depth
    if (depth - muStar - dp < 10.0 * exact::kMinIsectDepth || depth + muStar > 0.99 * exact::kMaxDistance) return false;
    double dAd = d.dot(q_.A * d);
    if (dAd != 0.0) {
        // The other root, from the sum of the roots of F(p_T + mu d) = 0.
        Vec3 gT = g_ + q_.A * (pT - P_);
        double other = depth - 2.0 * gT.dot(d) / dAd;
        double slack = 2.0 * muStar + rounding + 1e-9 * std::abs(other);
        bool harmless = other + slack < exact::kMinIsectDepth || other - slack > depth + muStar;
        if (!harmless) return false;
        if (std::abs(2.0 * gT.dot(d) / dAd) < 1e-3) return false; // nearly a double root
    }

    // Normal error.
    double reach = (pLin - P_).norm() + dp;
    double gMin = G_ - normA_ * reach;
    if (gMin < 0.5 * G_) return false;
    Vec3 nAt = orientation_ * (g_ + q_.A * (pLin - P_)).normalized();
    double dn = (nAt - nLin).norm() + 2.0 * normA_ * dp / gMin + 1e-14;
    // The shading normal faces the ray; the facing must not be in doubt.
    double facing = nLin.dot(d);
    if (facing <= dn + 1e-9) return false;
    // A refused prediction leaves `out` as it was (no NaN reaches a caller that looks anyway).
    if (!std::isfinite(dp) || !std::isfinite(dn) || !pLin.allFinite()) return false;
    out.point = pLin;
    out.normal = -nLin;
    out.pointError = dp;
    out.normalError = dn;
    return true;
}

} // namespace pencil::pencils
