#include "RayReach.h"

#include <algorithm>
#include <cmath>

namespace pencil::pencils {

using exact::Aabb;
using exact::Primitive;
using exact::PrimitiveKind;
using exact::Ray;

namespace {

// The stretch of depths along a ray outside which it cannot meet a surface (or be inside a
// region): narrowed by balls and boxes that hold it, widened by margins that keep every test
// on the safe side of rounding.
struct Stretch {
    double lo = -INFINITY, hi = INFINITY;
    bool empty() const { return !(lo <= hi); }
    // Narrowed to the chord of a ball (emptied where the line passes outside it).
    void ball(const Vec3& centre, double radius, const Ray& r) {
        const double r2 = radius * radius;
        const Vec3 oc = centre - r.origin;
        const double tca = oc.dot(r.direction), oc2 = oc.squaredNorm();
        const double halfChord2 = r2 - oc2 + tca * tca;
        const double slack = 1e-9 * (r2 + oc2) + 1e-12;
        if (halfChord2 < -slack) {
            lo = INFINITY;
            return;
        }
        const double h =
            std::sqrt(std::max(halfChord2, 0.0)) + std::sqrt(slack) + 1e-9 * (1.0 + std::abs(tca));
        lo = std::max(lo, tca - h);
        hi = std::min(hi, tca + h);
    }
    // Narrowed to the slab interval of a box (unchanged along an axis the ray runs parallel to
    // inside the slab; emptied outside it).
    void box(const Aabb& b, const Ray& r) {
        for (int i = 0; i < 3; ++i) {
            const double pad = 1e-9 * (1.0 + std::abs(b.min[i]) + std::abs(b.max[i]));
            const double lo3 = b.min[i] - pad - r.origin[i], hi3 = b.max[i] + pad - r.origin[i];
            const double d = r.direction[i];
            if (d == 0.0) {
                if (lo3 > 0.0 || hi3 < 0.0) lo = INFINITY;
                continue;
            }
            double t0 = lo3 / d, t1 = hi3 / d;
            if (t0 > t1) std::swap(t0, t1);
            const double m = 1e-9 * (1.0 + std::abs(t0) + std::abs(t1));
            lo = std::max(lo, t0 - m);
            hi = std::min(hi, t1 + m);
        }
    }
};

// Narrows `s` to where the ray can be inside the region of `c` as an intersection's child
// (its hits lie inside every other child): a ball for a sphere, the box of a bounded object
// whose inside stays within it, the same recursively for an intersection; an inverted child
// or an unbounded one constrains nothing.
void narrowToRegion(const Primitive& c, const Ray& r, Stretch& s, int depth) {
    if (c.inverted || depth > 8) return;
    if (c.kind == PrimitiveKind::Sphere) return s.ball(c.centre, c.radius, r);
    if (c.bounds.infinite() || c.insideLeaks || c.boxBounded) return;
    s.box(c.bounds, r);
    if (c.kind == PrimitiveKind::Intersection)
        for (const Primitive* k : c.children)
            if (!s.empty()) narrowToRegion(*k, r, s, depth + 1);
}

bool mayMeetWithin(const Primitive& p, const Ray& r, double far, int depth) {
    if (depth > 8) return true;
    Stretch s;
    if (p.kind == PrimitiveKind::Sphere) {
        s.ball(p.centre, p.radius, r);
        return !s.empty() && s.hi >= 0.0 && s.lo <= far;
    }
    if (p.bounds.infinite()) return true;
    s.box(p.bounds, r);
    if (s.empty()) return false;
    // Tested only for rays meeting its box, but then all its hits count, beyond the box too.
    if (p.boxBounded) return s.hi >= 0.0;
    const bool csg = p.kind == PrimitiveKind::Intersection || p.kind == PrimitiveKind::Union ||
                     p.kind == PrimitiveKind::Merge;
    if (csg && p.inverted) return true;
    if (s.hi < 0.0) return false;
    if (p.kind == PrimitiveKind::Intersection) {
        for (const Primitive* c : p.children)
            if (!s.empty()) narrowToRegion(*c, r, s, depth + 1);
    } else if (p.kind == PrimitiveKind::Union || p.kind == PrimitiveKind::Merge) {
        if (s.lo > far) return false;
        for (const Primitive* c : p.children)
            if (mayMeetWithin(*c, r, far, depth + 1)) return true;
        return false;
    }
    return !s.empty() && s.hi >= 0.0 && s.lo <= far;
}

} // namespace

bool mayMeet(const Primitive& p, const Ray& r, double far) { return mayMeetWithin(p, r, far, 0); }

} // namespace pencil::pencils
