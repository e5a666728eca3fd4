#include "PencilVolume.h"

#include <algorithm>
#include <cmath>

namespace pencil::pencils {

namespace {

// Relative margin for rounding in the tests (they decide topology, so err on "may meet").
constexpr double kMargin = 1e-9;

} // namespace

bool RayCone::mayMeetBall(const Vec3& c, double r) const {
    if (!std::isfinite(r)) return true;
    Vec3 v = c - apex;
    // The margin scales with |v|, bounded above by its 1-norm (one square root less per test).
    r += kMargin * (r + v.cwiseAbs().sum());
    double z = v.dot(axis);
    if (z + r < start || z - r > length) return false;
    // Signed distance to the lateral surface, a lower bound of the true distance where the
    // nearest point is the apex: perp cos - z sin <= r, compared squared (both sides are then
    // non-negative; no square root per node of the hierarchy).
    if (!(cosHalfAngle > 0.0)) return true; // wider than a half space: no cheap test (never built)
    const double reach = r + z * sinHalfAngle;
    if (reach < 0.0) return false;
    const double perp2 = (v - z * axis).squaredNorm();
    return perp2 * (cosHalfAngle * cosHalfAngle) <= reach * reach;
}

bool RayCone::mayMeetUnbounded(const Primitive& p) const {
    if (p.kind != exact::PrimitiveKind::Plane || !p.unrestricted()) return true;
    // The truncated cone is the hull of its two end disks: a linear function takes its
    // extremes on their rims.
    const Vec3& n = p.normal;
    double fa = n.dot(apex) + p.planeD;
    double along = n.dot(axis);
    double across = (n - along * axis).norm();
    double tanA = sinHalfAngle / cosHalfAngle;
    double f0 = fa + start * along, f1 = fa + length * along;
    double s0 = start * tanA * across, s1 = length * tanA * across;
    double lo = std::min(f0 - s0, f1 - s1), hi = std::max(f0 + s0, f1 + s1);
    double m = kMargin * (std::abs(fa) + std::abs(f1) + s1 + 1.0);
    return lo <= m && hi >= -m;
}

namespace {

// The box of a disk (centre, unit normal, radius): along each axis it reaches radius times the
// sine of the angle between that axis and the normal.
Aabb diskBox(const Vec3& centre, const Vec3& normal, double radius) {
    Vec3 reach = (Vec3::Ones() - normal.cwiseProduct(normal)).cwiseMax(0.0).cwiseSqrt() * radius;
    return Aabb{centre - reach, centre + reach};
}

Aabb padded(Aabb b, double size) {
    Vec3 pad = Vec3::Constant(kMargin * (size + b.min.cwiseAbs().maxCoeff() + b.max.cwiseAbs().maxCoeff() + 1.0));
    b.min -= pad;
    b.max += pad;
    return b;
}

} // namespace

Aabb RayCone::bounds() const {
    double tanA = sinHalfAngle / cosHalfAngle;
    Aabb near = diskBox(apex + start * axis, axis, start * tanA);
    Aabb far = diskBox(apex + length * axis, axis, length * tanA);
    return padded(Aabb{near.min.cwiseMin(far.min), near.max.cwiseMax(far.max)}, length * (1.0 + tanA));
}

Aabb ShadowCapsule::bounds() const {
    Vec3 end = start + length * direction;
    Aabb b{start.cwiseMin(end) - Vec3::Constant(radius), start.cwiseMax(end) + Vec3::Constant(radius)};
    return padded(b, length + radius);
}

bool coneOfRays(const std::vector<Ray>& rays, RayCone& cone) {
    return coneOfRays(rays, [](const Ray& r) -> const Ray& { return r; }, cone);
}

bool coneOfSpread(const Vec3& mean, const Vec3& centre, double cosMin, double reach, RayCone& cone) {
    if (cosMin < 0.5) return false; // wider than 60 degrees
    // A little extra angle for rounding in the directions.
    double sinA = std::sqrt(std::max(0.0, 1.0 - cosMin * cosMin)) + 1e-9;
    sinA = std::min(sinA, 0.87);
    double cosA = std::sqrt(1.0 - sinA * sinA);
    double tanA = sinA / cosA;
    // Set the apex back so that the origins' ball lies inside: a ray from within `reach` of
    // the centre, at most the half-angle off the axis, then stays inside (perpendicular offset
    // <= reach + t sin, axial distance from the apex >= reach / tan + t cos).
    reach *= 1.0 + 1e-9;
    double back = reach > 0 ? reach / tanA + reach : 0.0;
    cone.apex = centre - back * mean;
    cone.axis = mean;
    cone.cosHalfAngle = cosA;
    cone.sinHalfAngle = sinA;
    cone.setBack = back + reach;
    cone.start = std::max(0.0, back - reach); // no ray has a point behind its origin
    cone.length = cone.setBack + 1.01 * exact::kMaxDistance;
    return true;
}

bool shadowCone(const Vec3& light, const Vec3& centre, double radius, RayCone& cone) {
    Vec3 v = centre - light;
    double d = v.norm();
    if (!(d > 0) || radius >= 0.9 * d) return false;
    double sinA = std::min(0.9, radius / d * (1.0 + 1e-9) + 1e-12);
    cone.apex = light;
    cone.axis = v / d;
    cone.sinHalfAngle = sinA;
    cone.cosHalfAngle = std::sqrt(1.0 - sinA * sinA);
    cone.length = d + radius;
    return true;
}

namespace {

// A sphere and a ball seen from a point light: their distances from it, and the widest angle
// of a ray from the light to the ball off the axis to the sphere's centre (the axes' angle
// plus the cone's half-angle). False where the light lies in or too near the ball.
bool seenFromLight(const Vec3& light, const Vec3& centre, double radius, const Primitive& sphere, double& dS,
                   double& dB, double& widest) {
    const Vec3 toSphere = sphere.centre - light, toBall = centre - light;
    dS = toSphere.norm();
    dB = toBall.norm();
    if (!(radius < 0.9 * dB)) return false;
    widest = std::acos(std::clamp(toBall.dot(toSphere) / (dB * dS), -1.0, 1.0)) + std::asin(radius / dB);
    return true;
}

} // namespace

bool inUmbra(const Vec3& light, const Vec3& centre, double radius, const Primitive& occluder) {
    if (!occluder.plainSphere()) return false;
    constexpr double tolerance = exact::kSmallTolerance;
    double dS, dB, widest;
    if (!seenFromLight(light, centre, radius, occluder, dS, dB, widest)) return false;
    if (!(dS > occluder.radius + 2.0 * tolerance && dB - radius > dS + 2.0 * tolerance)) return false;
    return widest < std::asin(occluder.radius / dS) - 1e-9;
}

bool crossesTwice(const Vec3& light, const Vec3& centre, double radius, const Primitive& glass) {
    if (!glass.plainSphere()) return false;
    constexpr double tolerance = exact::kSmallTolerance;
    const double r = glass.radius;
    double dS, dB, widest;
    if (!seenFromLight(light, centre, radius, glass, dS, dB, widest)) return false;
    if (!(dS > r + 2.0 * tolerance && dB - radius > dS + r + 2.0 * tolerance && widest < 0.5 * M_PI)) return false;
    // The widest ray's distance from the centre, and its half chord.
    const double offAxis = dS * std::sin(widest) * (1.0 + 1e-9);
    const double halfChord2 = r * r - offAxis * offAxis;
    if (!(halfChord2 > 4.0 * tolerance * tolerance)) return false; // every half chord over twice the tolerance
    // The least cosine at either crossing (half chord over radius), and hitPrecision's terms
    // with the longest distances a shadow ray of the ball has, from the ball and from the sphere.
    const double cosine = std::sqrt(halfChord2) / r;
    const double far = dB + radius, sphereNorm = glass.centre.norm();
    const double fromBall = ((far + dS) * (far + dS) + r * r) / (r * cosine) + centre.norm() + radius + far + sphereNorm;
    const double fromSphere = 2.0 * r / cosine + 2.0 * sphereNorm + 3.0 * r;
    return exact::kRootRounding * std::max(fromBall, fromSphere) / cosine < 0.1 * tolerance;
}

bool ShadowCapsule::mayMeetBall(const Vec3& c, double r) const {
    if (!std::isfinite(r)) return true;
    double t = std::clamp((c - start).dot(direction), 0.0, length);
    double dist = (c - (start + t * direction)).norm();
    return dist <= (r + radius) * (1.0 + kMargin) + kMargin;
}

bool ShadowCapsule::mayMeetUnbounded(const Primitive& p) const {
    if (p.kind != exact::PrimitiveKind::Plane || !p.unrestricted()) return true;
    double f0 = p.normal.dot(start) + p.planeD;
    double f1 = f0 + length * p.normal.dot(direction);
    double m = radius + kMargin * (std::abs(f0) + std::abs(f1) + 1.0);
    return std::min(f0, f1) <= m && std::max(f0, f1) >= -m;
}

} // namespace pencil::pencils
