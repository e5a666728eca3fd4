#pragma once
// Prepared geometry for exact ray tracing: every object of the Scene becomes a Primitive with
// the intersection, inside test and normal POV-Ray 3.7 uses for it (its tolerances included),
// CSG nodes hold their children. Dispatch is a switch on the kind, not a virtual call per ray.
#include "pencil/parser/Scene.h"
#include "pencil/tracer/Quadric.h"

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace pencil::exact {

// POV-Ray's constants (frame.h): the tracer's behaviour at grazing angles depends on them.
constexpr double kEpsilon = 1e-10;
constexpr double kDepthTolerance = 1e-6;  // primitives' own minimum depth
constexpr double kMinIsectDepth = 1e-4;   // every ray
constexpr double kMaxDistance = 1e7;
constexpr double kBoundHuge = 2e10;
constexpr double kSmallTolerance = 1e-3;  // shadow rays
constexpr double kConeTolerance = 1e-9;
// Four units of rounding: the relative error allowed each computed term in the bounds on how
// far an exact hit can lie from its surface (pencils' hitPrecision and its kin).
constexpr double kRootRounding = 4.0 * 1.1102230246251565e-16;

struct Ray {
    Vec3 origin;
    Vec3 direction; // unit length
};

struct Aabb {
    Vec3 min = Vec3::Constant(-kBoundHuge), max = Vec3::Constant(kBoundHuge);
    bool infinite() const { return (max - min).maxCoeff() >= kBoundHuge; }
    // Boxes that overlap or touch (an unbounded box overlaps every box).
    bool overlaps(const Aabb& o) const {
        return (min.array() <= o.max.array()).all() && (o.min.array() <= max.array()).all();
    }
    // Slab test; inline because the BVH traversal calls it for every node it visits.
    bool hit(const Vec3& origin, const Vec3& invDir, double tMax) const {
        double t0 = 0.0, t1 = tMax;
        for (int i = 0; i < 3; ++i) {
            double a = (min[i] - origin[i]) * invDir[i];
            double b = (max[i] - origin[i]) * invDir[i];
            if (a > b) std::swap(a, b);
            // NaN (0 * inf on a slab edge) must not reject: compare so that NaN keeps the interval.
            if (a > t0) t0 = a;
            if (b < t1) t1 = b;
            if (t0 > t1) return false;
        }
        return true;
    }
};

struct Primitive;

struct Hit {
    double depth = 0;
    Vec3 point;
    const Primitive* primitive = nullptr;
    int part = 0; // which face: box side, cone side/base/cap
};

enum class PrimitiveKind : std::uint8_t { Sphere, Ellipsoid, Plane, Box, Cone, Cylinder, Quadric, Torus, Disc, Poly, Glyph, Union, Merge, Intersection };

struct Primitive {
    PrimitiveKind kind = PrimitiveKind::Sphere;
    bool inverted = false;
    bool noShadow = false;    // no hit on it (a CSG node: on any of its children) stops a shadow ray
    bool noShadowHit = false; // hits on it are ignored by shadow rays: the object POV-Ray's bounding
                              // hierarchy holds it in (a split union's children stand alone) has no_shadow
    bool opaque = true; // no filter or transmit anywhere in its texture
    // The region inside (for CSG and clipping) reaches beyond `bounds` (a disc's half-space, an
    // open cone's infinite one), so a CSG node or clipped object built on it can have hits
    // outside its own narrowed box; POV-Ray's bounding hierarchy never tests a ray that
    // misses that box, so such a top-level object is tested only for rays meeting it (cullByBox,
    // applied through boxBounded).
    bool insideLeaks = false;
    bool cullByBox = false;
    // A union POV-Ray splits (Link_To_Frame): not in the hierarchy itself, its children are.
    bool split = false;
    const Texture* texture = nullptr;
    const Texture* insideTexture = nullptr; // interior_texture: for rays that meet the surface from inside
    const Interior* interior = nullptr;
    // The place in the scene of the top-level object (or split union's child) that holds it:
    // breaks exact ties between surfaces.
    int order = 0;
    const Primitive* top = nullptr; // the object of the hierarchy it belongs to (itself if one)

    // Geometry. Sphere: world centre/radius. Ellipsoid: object centre/radius + transform.
    Vec3 centre = Vec3::Zero();
    double radius = 1.0;
    Vec3 corner1, corner2; // box, object space, ordered
    double coneDist = 0;   // cone: canonical z of the base (0 for cylinders)
    bool closed = true;    // cone/cylinder caps
    Vec3 normal;           // plane: unit world normal
    double planeD = 0;     // plane: n.x + d = 0
    Quadric quadric;       // quadric: world coefficients
    double minorRadius = 0; // torus: `radius` is the major radius, both in object space
    bool sturm = false;     // torus: roots by Sturm sequences
    int polyOrder = 0;                 // poly: order (3 or 4) and coefficients in POV-Ray's term order,
    std::vector<double> polyCoefficients; // in object space (`transform`)
    const Glyph* glyph = nullptr; // glyph: its outline (the scene's), in glyph space (`transform`)
    double glyphDepth = 0;        // glyph: the extrusion, z from 0 to it
    double hole2 = 0;       // disc: squared hole and outer radii, in disc space (`transform`)
    double outer2 = 0;
    bool transformed = false;
    Transform transform;   // object (or canonical) space -> world

    std::vector<const Primitive*> children; // CSG
    std::vector<const Primitive*> clips;    // clipped_by
    std::vector<const Primitive*> boundedBy; // bounded_by: only rays meeting each (or starting inside) test it
    bool boxBounded = false; // bounded_by on a top-level object: only rays meeting `bounds` test it
    // Neither clipped nor bounded: its hits are all of its surface's.
    bool unrestricted() const { return clips.empty() && boundedBy.empty() && !boxBounded; }
    // A sphere whose surface is all of it: neither clipped, bounded nor inverted.
    bool plainSphere() const { return kind == PrimitiveKind::Sphere && unrestricted() && !inverted; }
    Aabb bounds;
    // A ball holding every point of the surface, for the pencil volumes' tests (exact for
    // balls): the sphere itself, the lens two spheres of an intersection bound (much tighter
    // than the ball around their box), else the ball around `bounds`; radius infinite if none.
    Vec3 ballCentre = Vec3::Zero();
    double ballRadius = INFINITY;

    // All intersections with 0 < depth (after the primitive's own tolerances and clipping).
    void intersect(const Ray& ray, std::vector<Hit>& out, std::uint64_t& tests) const;
    bool inside(const Vec3& p) const;
    // The geometric normal at a hit, before the inverse flag and before facing the ray.
    Vec3 normalAt(const Hit& hit) const;
};

// A plane's depth along a ray, -(n.o + d) / (n.d), and n.d (POV-Ray's Plane::Intersect, which
// finds no hit where |n.d| < kEpsilon): the one expression every caller uses, so that a depth
// worked out for a proof is the intersection routine's to the bit.
inline double planeDepth(const Primitive& p, const Ray& ray, double& nd) {
    nd = p.normal.dot(ray.direction);
    return -(p.normal.dot(ray.origin) + p.planeD) / nd;
}

} // namespace pencil::exact
