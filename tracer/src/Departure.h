#pragma once
// Whether a ray that leaves a convex object can meet it again: the facts behind pencils that
// leave an object (their proofs skip it) and its own shadows (a lit point on its outside casts
// none on it).
#include "Primitive.h"

namespace pencil::pencils {

// The ray cannot meet `p` at any depth from kMinIsectDepth on (where the nearest-hit search
// begins), rounding included: `p` is an intersection (a difference too), which lies inside
// each of its pieces that is not inverted, and the ray stays outside one of them that is a
// sphere, an ellipsoid, a half-space or a box from that depth on. False for anything else.
bool leavesIntersection(const exact::Primitive& p, const exact::Ray& ray);

// The hit on an intersection (a difference too) lies on a piece that is not inverted, a
// sphere or a half-space, which the ray reaches from outside, so that its facing normal is the
// piece's outward one: a shadow ray leaving it toward a light on that side (cosine above zero)
// leaves the piece, and with it the intersection, for good (the hit lies within a sphere's or
// a plane's precision of the piece). False for anything else.
bool reachedFromOutside(const exact::Primitive& p, const exact::Hit& hit, const exact::Ray& ray);

// How far the exact tracer's computed hit on `p` (a sphere or plane) can lie from the true
// surface, along the ray: the sphere's roots lose |o - c|^2 eps / h to cancellation (h the half
// chord), a plane's t its cancellation in n.o + d; both lose (|o| + t) eps in o + t d (eps
// kRootRounding; the lengths taken as their 1-norms, at most sqrt(3) more, no square roots).
// A shadow ray toward a light at cosine c from a point inside by E meets the surface again at
// depth E / c: the self-shadow and crossing arguments hold only where that stays under the
// shadow tolerance. Other kinds: infinite.
double hitPrecision(const exact::Primitive& p, const exact::Ray& ray, const Vec3& hit);

// A shadow ray from `hit`, an exact hit within `precision` of its surface reached from
// inside, toward a point light at `light` meets `p` exactly once as the exact shadow search
// counts hits (ExactTracer::shadow: beyond kSmallTolerance from either end), where it leaves
// it. `p` is a plain sphere or an intersection of plain spheres (convex: a ray inside leaves
// it once, for good). The ray heads into the piece it starts on, so that piece's near root is
// the point's own (within precision / cos of it, kept under a tenth of kSmallTolerance) and
// the point lies clearly inside the other pieces (their near roots behind it); the exit, the
// nearest far root, is farther than twice kSmallTolerance, lies clearly inside the other
// pieces (no rim within rounding), is precise to a tenth of kSmallTolerance as the search's
// next start, and comes before the light by more than twice kSmallTolerance. False for
// anything else.
bool crossesOnce(const exact::Primitive& p, const exact::Hit& hit, double precision, const Vec3& light);

} // namespace pencil::pencils
