#include "Departure.h"

#include <algorithm>
#include <cmath>
#include <span>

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
    // The ray in the piece's own space where it has one (the same depths along it).
    Vec3 q = ray.origin, e = ray.direction;
    if (piece.kind == PrimitiveKind::Ellipsoid || (piece.kind == PrimitiveKind::Box && piece.transformed)) {
        const auto& inverse = piece.transform.inverse;
        q = inverse.block<3, 3>(0, 0) * q + inverse.block<3, 1>(0, 3);
        e = inverse.block<3, 3>(0, 0) * e;
    }
    switch (piece.kind) {
    case PrimitiveKind::Plane: {
        const double nd = piece.normal.dot(ray.direction);
        const double height = piece.normal.dot(ray.origin + t0 * ray.direction) + piece.planeD;
        return nd >= 0.0 && height > exact::kEpsilon + 1e-12 * (ray.origin.norm() + std::abs(piece.planeD) + 1.0);
    }
    case PrimitiveKind::Sphere:
    case PrimitiveKind::Ellipsoid: {
        const Vec3 v = q - piece.centre;
        const double r2 = piece.radius * piece.radius;
        return v.dot(e) >= 0.0 &&
               (v + t0 * e).squaredNorm() > r2 * (1.0 + 1e-9) + 1e-12 * (q.squaredNorm() + piece.centre.squaredNorm());
    }
    case PrimitiveKind::Box: {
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

double hitPrecision(const exact::Primitive& p, const exact::Ray& ray, const Vec3& hit) {
    const double t = (hit - ray.origin).lpNorm<1>(), o = ray.origin.lpNorm<1>();
    if (p.kind == PrimitiveKind::Sphere) {
        const double h = std::abs((hit - p.centre).dot(ray.direction));
        return exact::kRootRounding * (((ray.origin - p.centre).squaredNorm() + p.radius * p.radius) / std::max(h, 1e-300) +
                                       o + t + p.centre.lpNorm<1>());
    }
    if (p.kind == PrimitiveKind::Plane) {
        const double nd = std::abs(p.normal.dot(ray.direction));
        return exact::kRootRounding *
               ((std::abs(p.normal.dot(ray.origin)) + std::abs(p.planeD)) / std::max(nd, 1e-300) + o + t);
    }
    return INFINITY;
}

bool crossesOnce(const exact::Primitive& p, const exact::Hit& hit, double precision, const Vec3& light) {
    const bool ball = p.plainSphere();
    if (!ball && !plainIntersection(p)) return false;
    const std::span<const exact::Primitive* const> pieces =
        ball ? std::span<const exact::Primitive* const>(&hit.primitive, 1) : std::span<const exact::Primitive* const>(p.children);
    const exact::Primitive* own = hit.primitive;
    if (ball ? own != &p : std::find(pieces.begin(), pieces.end(), own) == pieces.end()) return false;
    constexpr double tolerance = exact::kSmallTolerance;
    const Vec3 toLight = light - hit.point;
    const double distance = toLight.norm();
    const Vec3 L = toLight / distance;
    if (ball) { // the common case, in fewer steps: no rims, and the exit as precise as the entry
        const Vec3 v = hit.point - p.centre;
        const double r = p.radius, b = v.dot(L), cosine = -b / r;
        if (!(cosine > 0.0 && precision / cosine < 0.1 * tolerance)) return false;
        const double exit = -b + std::sqrt(std::max(b * b - (v.squaredNorm() - r * r), 0.0));
        // hitPrecision's terms from the point, with |v| <= 1.01 r (the point is on the ball)
        // and |point| + exit + |centre| <= 2 |centre| + 3.01 r.
        const double exitPrecision = exact::kRootRounding * (2.03 * r * r / -b + 2.0 * p.centre.lpNorm<1>() + 3.01 * r);
        return exit > 2.0 * tolerance && exit < distance - 2.0 * tolerance && v.squaredNorm() < 1.02 * r * r &&
               exitPrecision / cosine < 0.1 * tolerance;
    }
    double exit = INFINITY;
    const exact::Primitive* out = nullptr;
    for (const exact::Primitive* piece : pieces) {
        if (!piece->plainSphere()) return false;
        const Vec3 v = hit.point - piece->centre;
        const double r2 = piece->radius * piece->radius, b = v.dot(L), q = v.squaredNorm() - r2;
        if (piece == own) {
            const double cosine = -b / piece->radius; // with the inward normal
            if (!(cosine > 0.0 && precision / cosine < 0.1 * tolerance)) return false;
        } else if (!(q < -1e-9 * r2)) {
            return false; // on or near another piece: a rim
        }
        const double far = -b + std::sqrt(std::max(b * b - q, 0.0));
        if (far < exit) {
            exit = far;
            out = piece;
        }
    }
    if (!(exit > 2.0 * tolerance && exit < distance - 2.0 * tolerance)) return false;
    // The exit point, clearly inside every other piece, and how precisely the search from the
    // hit finds it (its cosine: the half chord h over the radius).
    const Vec3 at = hit.point + exit * L;
    for (const exact::Primitive* piece : pieces)
        if (piece != out && !((at - piece->centre).squaredNorm() < piece->radius * piece->radius * (1.0 - 1e-9))) return false;
    const double h = std::abs((at - out->centre).dot(L));
    return hitPrecision(*out, exact::Ray{hit.point, L}, at) / (h / out->radius) < 0.1 * tolerance;
}

} // namespace pencil::pencils
