#pragma once
// Conservative volumes swept by the rays of a pencil, tested against object bounds the way
// beam tracing tests beams (Heckbert & Hanrahan 1984): a pencil may use its surfaces' linear
// model only if no object other than the one found can meet any of its rays, and corner rays
// alone would miss a small object between them. A test that says "may meet" can be wrong only
// in the safe direction (the pencil is split or traced exactly).
#include "Primitive.h"

#include <algorithm>
#include <vector>

namespace pencil::pencils {

using exact::Aabb;
using exact::Primitive;
using exact::Ray;

// A truncated circular cone: every point whose axial coordinate from the apex lies in
// [start, length] and whose angle from the axis is at most the half-angle.
struct RayCone {
    Vec3 apex = Vec3::Zero(), axis = Vec3::UnitZ();
    double cosHalfAngle = 1, sinHalfAngle = 0;
    double start = 0, length = 0;
    double setBack = 0; // axial coordinate of the rays' origins' ball's far side: a ray at depth t
                        // lies at axial coordinate <= setBack + t

    bool mayMeetBall(const Vec3& centre, double radius) const;
    // Planes are tested exactly; other unbounded objects always may meet.
    bool mayMeetUnbounded(const Primitive& p) const;
    // A box holding the truncated cone (the hull of its end disks), padded for rounding: a box
    // apart from it cannot meet the cone.
    Aabb bounds() const;
};

// A cone holding every ray of a set from its origin on: apex behind the origins so that the
// origins' ball lies inside, half-angle the largest angle of a direction from the mean, length
// what a ray can travel (POV-Ray's MAX_DISTANCE) plus the set-back. False when the directions
// spread too far (more than about 60 degrees) for a useful cone.
bool coneOfRays(const std::vector<Ray>& rays, RayCone& cone);

// The cone from the spread of a set: its unit mean direction, the centre of its origins, the
// least cosine of a direction from the mean and the largest distance of an origin from the centre.
bool coneOfSpread(const Vec3& mean, const Vec3& centre, double cosMin, double reach, RayCone& cone);

// coneOfRays over any container whose elements give their ray through rayOf (no copy of the rays).
template <class Items, class RayOf>
bool coneOfRays(const Items& items, RayOf rayOf, RayCone& cone) {
    if (items.empty()) return false;
    Vec3 mean = Vec3::Zero(), centre = Vec3::Zero();
    for (const auto& item : items) {
        const Ray& r = rayOf(item);
        mean += r.direction;
        centre += r.origin;
    }
    if (mean.norm() < 1e-12) return false;
    mean.normalize();
    centre /= static_cast<double>(items.size());
    double cosMin = 1.0, reach = 0.0;
    for (const auto& item : items) {
        const Ray& r = rayOf(item);
        cosMin = std::min(cosMin, r.direction.dot(mean));
        reach = std::max(reach, (r.origin - centre).norm());
    }
    return coneOfSpread(mean, centre, cosMin, reach, cone);
}

// The cone from a point light to a ball of radius `radius` around `centre` holding every
// shaded point of a pencil: it holds every shadow ray of the pencil. False when the light lies
// inside or too near the ball.
bool shadowCone(const Vec3& light, const Vec3& centre, double radius, RayCone& cone);

// Every shadow ray from the ball toward the point light meets the plain sphere `occluder`
// where the shadow search counts hits (beyond kSmallTolerance from either end): the cone from
// the light to the ball lies within the sphere's angular radius seen from the light (the axes'
// angle plus the cone's half-angle under it), the light lies outside the sphere and the ball
// farther from it than the sphere's centre, each by more than twice kSmallTolerance (so the
// entry on the light's side, at most that far from the light, lies between). An opaque such
// occluder leaves the light nothing to give anywhere in the ball: the umbra.
bool inUmbra(const Vec3& light, const Vec3& centre, double radius, const Primitive& occluder);

// Every shadow ray from the ball toward the point light crosses the plain sphere `glass`
// twice where the shadow search counts hits, and nothing of it else: the ball lies beyond the
// whole sphere from the light, and the light outside it, each by more than twice
// kSmallTolerance; the cone to the ball stays far enough inside the sphere's angular radius
// that every chord is longer than twice kSmallTolerance; and the hits are precise enough
// (within a tenth of kSmallTolerance along the ray at the shallowest crossing) that each
// search that starts on the sphere finds its own start behind it.
bool crossesTwice(const Vec3& light, const Vec3& centre, double radius, const Primitive& glass);

// The shadow rays of a parallel light from a ball of points: the ball swept along the light
// direction over `length`.
struct ShadowCapsule {
    Vec3 start = Vec3::Zero(), direction = Vec3::UnitZ();
    double length = 0, radius = 0;

    bool mayMeetBall(const Vec3& centre, double radius) const;
    bool mayMeetUnbounded(const Primitive& p) const;
    Aabb bounds() const;
};

// A volume's test against a bounded top-level object: its box against the volume's, then the
// ball holding it (its own sphere, a lens's, or its box's; Primitive::ballRadius).
// An intersection lies in each of its plain sphere children too: a volume must meet all of
// them (a lens seen edge on is much thinner than its ball).
template <class Volume>
bool mayMeetObject(const Volume& v, const Aabb& volumeBounds, const Primitive& p) {
    if (!volumeBounds.overlaps(p.bounds) || !v.mayMeetBall(p.ballCentre, p.ballRadius)) return false;
    if (p.kind == exact::PrimitiveKind::Intersection)
        for (const Primitive* c : p.children)
            if (c->plainSphere() && !v.mayMeetBall(c->centre, c->radius * (1 + 1e-9)))
                return false;
    return true;
}

} // namespace pencil::pencils
