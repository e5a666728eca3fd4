#include "Departure.h"

#include <algorithm>
#include <cmath>

namespace pencil::pencils {

namespace {

using exact::PrimitiveKind;

bool plainIntersection(const exact::Primitive& p) {
    return p.kind == PrimitiveKind::Intersection && !p.inverted && p.unrestricted();
}

// The ray stays off a piece's surface and out of its inside (Primitive::inside: a plane
// counts up to kEpsilon above it as inside, a box its faces) at every depth from
// kMinIsectDepth on. The distance from a sphere's centre (in an ellipsoid's own space) and
// the height above a plane grow along a ray that points away, so the point at that depth
// decides; a box is left behind where the ray's slab interval ends before that depth or is
// empty. Margins cover the rounding of the points and of the inside tests.
bool staysOutside(const exact::Primitive& piece, const exact::Ray& ray) {
    if (piece.inverted || !piece.unrestricted()) return false;
    constexpr double t0 = exact::kMinIsectDepth;
    const auto& inverse = piece.transform.inverse;
    switch (piece.kind) {
    case PrimitiveKind::Plane: {
        const double nd = piece.normal.dot(ray.direction);
        const double height = piece.normal.dot(ray.origin + t0 * ray.direction) + piece.planeD;
        return nd >= 0.0 && height > exact::kEpsilon + 1e-12 * (ray.origin.norm() + std::abs(piece.planeD) + 1.0);
    }
    case PrimitiveKind::Sphere:
    case PrimitiveKind::Ellipsoid: {
        Vec3 q = ray.origin, e = ray.direction;
        if (piece.kind == PrimitiveKind::Ellipsoid) {
            q = inverse.block<3, 3>(0, 0) * q + inverse.block<3, 1>(0, 3);
            e = inverse.block<3, 3>(0, 0) * e;
        }
        const Vec3 v = q - piece.centre;
        const double r2 = piece.radius * piece.radius;
        return v.dot(e) >= 0.0 &&
               (v + t0 * e).squaredNorm() > r2 * (1.0 + 1e-9) + 1e-12 * (q.squaredNorm() + piece.centre.squaredNorm());
    }
    case PrimitiveKind::Box: {
        Vec3 q = ray.origin, e = ray.direction;
        if (piece.transformed) {
            q = inverse.block<3, 3>(0, 0) * q + inverse.block<3, 1>(0, 3);
            e = inverse.block<3, 3>(0, 0) * e;
        }
        const double size = q.norm() + piece.corner1.norm() + piece.corner2.norm() + 1.0;
        const double slack = 1e-9 * size; // in object space, about the box
        double enter = -INFINITY, leave = INFINITY;
        for (int k = 0; k < 3; ++k) {
            const double lo = piece.corner1[k] - slack, hi = piece.corner2[k] + slack;
            if (e[k] == 0.0) {
                if (q[k] < lo || q[k] > hi) return true; // beside the slab all along
                continue;
            }
            double a = (lo - q[k]) / e[k], b = (hi - q[k]) / e[k];
            if (a > b) std::swap(a, b);
            enter = std::max(enter, a);
            leave = std::min(leave, b);
        }
        // The widened box is behind the depth, or the ray passes beside it.
        return leave < t0 * (1.0 - 1e-6) || enter > leave * (1.0 + 1e-9) + 1e-9 * size;
    }
    default:
        return false;
    }
}

} // namespace

bool leavesIntersection(const exact::Primitive& p, const exact::Ray& ray) {
    return plainIntersection(p) && std::any_of(p.children.begin(), p.children.end(), [&](const exact::Primitive* piece) {
               return staysOutside(*piece, ray);
           });
}

bool reachedFromOutside(const exact::Primitive& p, const exact::Hit& hit, const exact::Ray& ray) {
    if (!plainIntersection(p)) return false;
    const exact::Primitive& piece = *hit.primitive;
    if (std::find(p.children.begin(), p.children.end(), &piece) == p.children.end()) return false;
    if (piece.inverted || !piece.unrestricted()) return false;
    if (piece.kind == PrimitiveKind::Plane) return piece.normal.dot(ray.direction) < 0.0;
    // (The self-shadow argument needs the precision of a sphere's or a plane's hits.)
    return piece.kind == PrimitiveKind::Sphere && (hit.point - piece.centre).dot(ray.direction) < 0.0;
}

bool crossesOnce(const exact::Primitive& sphere, const Vec3& point, double precision, const Vec3& light) {
    if (!sphere.plainSphere()) return false;
    const double r = sphere.radius, tolerance = exact::kSmallTolerance;
    if (!((light - sphere.centre).norm() > r + 2.0 * tolerance)) return false;
    const Vec3 toLight = (light - point).normalized();
    const double chord = -2.0 * (point - sphere.centre).dot(toLight);
    const double cosine = chord / (2.0 * r); // with the inward normal
    return chord > 2.0 * tolerance && precision / cosine < 0.1 * tolerance;
}

} // namespace pencil::pencils
