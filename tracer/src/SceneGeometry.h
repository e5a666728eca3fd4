#pragma once
// The scene's objects as prepared primitives, with a bounding volume hierarchy over the
// bounded top-level objects (planes, quadrics and inverted objects are tested separately).
#include "Primitive.h"

#include <deque>
#include <memory>

namespace pencil::exact {

struct RayCounters {
    std::uint64_t camera = 0, reflection = 0, refraction = 0, shadow = 0, tests = 0;
};

class SceneGeometry {
public:
    explicit SceneGeometry(const Scene& scene);

    // Nearest hit with kMinIsectDepth <= depth < maxDepth (POV-Ray's FindIntersection).
    // For shadow rays, objects with no_shadow are skipped and hits closer than
    // kSmallTolerance ignored.
    bool nearest(const Ray& ray, double maxDepth, bool shadowRay, Hit& best, std::vector<Hit>& scratch,
                 RayCounters& counters) const;

private:
    struct Node {
        Aabb box;
        int left = -1, right = -1; // children, or -1 for a leaf
        int first = 0, count = 0;  // leaf: range in ordered_
    };
    const Primitive* build(const Object& object, bool invert);
    int buildBvh(int first, int count);
    void consider(const Primitive& p, const Ray& ray, bool shadowRay, double& closest, Hit& best, bool& found,
                  std::vector<Hit>& scratch, RayCounters& counters) const;

    std::deque<Primitive> store_;                 // stable addresses
    std::vector<const Primitive*> unbounded_;
    std::vector<const Primitive*> ordered_;       // bounded top-level objects, BVH leaf order
    std::vector<Node> nodes_;
    int order_ = 0; // scene order of the top-level object being built
};

} // namespace pencil::exact
