#pragma once
// The scene's objects as prepared primitives, with a bounding volume hierarchy over the
// bounded top-level objects (planes, quadrics and inverted objects are tested separately).
#include "Primitive.h"

#include <deque>
#include <memory>
#include <span>

namespace pencil::exact {

struct RayCounters {
    std::uint64_t camera = 0, reflection = 0, refraction = 0, shadow = 0, tests = 0;
    std::uint64_t sceneSearches = 0, listSearches = 0; // nearest-hit searches: whole scene, given lists
};

class SceneGeometry {
public:
    // The top-level objects with an interior whose box holds `point`, in scene order (those a
    // camera ray starting there may start inside): a point query of the hierarchy.
    void boxesHolding(const Vec3& point, std::vector<const Primitive*>& out) const;
    explicit SceneGeometry(const Scene& scene);

    // Nearest hit with kMinIsectDepth <= depth < maxDepth (POV-Ray's FindIntersection).
    // For shadow rays, objects with no_shadow are skipped and hits closer than
    // kSmallTolerance ignored.
    bool nearest(const Ray& ray, double maxDepth, bool shadowRay, Hit& best, std::vector<Hit>& scratch,
                 RayCounters& counters) const;

    // The same search over a list that holds every object the ray can meet.
    bool nearestAmong(std::span<const Primitive* const> objects, const Ray& ray, double maxDepth, bool shadowRay,
                      Hit& best, std::vector<Hit>& scratch, RayCounters& counters) const;

    // Whether a shadow ray meets any object (no_shadow ones skipped) with kSmallTolerance < depth
    // < maxDepth: the first hit found ends the search. Searches `among` when given, else the scene.
    bool occluded(const Ray& ray, double maxDepth, const std::vector<const Primitive*>* among,
                  std::vector<Hit>& scratch, RayCounters& counters) const;
    // No object has filter or transmit anywhere: any hit between a point and a light blocks it
    // completely, so shadow rays need not find the nearest hit.
    bool opaqueShadows() const { return opaqueShadows_; }

    // Every top-level object whose bounds may meet `volume` (a conservative test), appended to
    // `out`; objects with no_shadow are left out for shadow volumes. Returns false, with `out`
    // incomplete, as soon as more than `limit` were found.
    // (Volume provides mayMeetBall(centre, radius), mayMeetUnbounded(primitive) and bounds();
    // mayMeetObject is found by argument-dependent lookup.)
    template <class Volume>
    bool objectsMeeting(const Volume& volume, bool shadowRay, std::size_t limit, std::vector<const Primitive*>& out) const;

private:
    struct Node {
        Aabb box;
        int left = -1, right = -1; // children, or -1 for a leaf
        int first = 0, count = 0;  // leaf: range in ordered_
        int axis = 0;              // inner node: the split axis (left holds the lower centres)
        Vec3 ballCentre = Vec3::Zero(); // the box's bounding ball, for the pencil volumes' tests
        double ballRadius = 0;
    };
    // How POV-Ray's parser and bounding hierarchy see no_shadow along the path to an object:
    // the flag inherited from its parents, whether it still stands alone in the hierarchy (the
    // top level, or a child of a split union), and the flag of the object that holds it there.
    // Inside any other object (a merge, an intersection, a clipped union) POV-Ray's shadow rays
    // take every child's hits: only the holding object's flag counts.
    struct ShadowPath {
        bool inherited = false, standsAlone = true, heldFlag = false;
    };
    const Primitive* build(const Object& object, bool invert, ShadowPath path);
    // An object built at the top level: into the hierarchy, or its children if it is split.
    void addToHierarchy(const Primitive& p, std::vector<const Primitive*>& bounded);
    static void containingBall(Primitive& p); // sets p.ballCentre, p.ballRadius
    int buildBvh(int first, int count);
    // Visits the bounded objects whose boxes the ray meets before maxDepth (read at every node:
    // a nearest-hit search shortens it as it goes), nearer subtrees first; stops when visit
    // returns true, and returns whether it did.
    template <class Visit>
    bool traverse(const Ray& ray, const double& maxDepth, Visit visit) const;
    bool blocks(const Primitive& p, const Ray& ray, double maxDepth, std::vector<Hit>& scratch,
                RayCounters& counters) const;
    void consider(const Primitive& p, const Ray& ray, bool shadowRay, double& closest, Hit& best, bool& found,
                  std::vector<Hit>& scratch, RayCounters& counters) const;

    std::deque<Primitive> store_;                 // stable addresses
    std::vector<const Primitive*> unbounded_;
    std::vector<const Primitive*> ordered_;       // bounded top-level objects, BVH leaf order
    std::vector<Node> nodes_;
    int order_ = 0; // scene order of the next object of the hierarchy
    bool opaqueShadows_ = true;
};

template <class Volume>
bool SceneGeometry::objectsMeeting(const Volume& volume, bool shadowRay, std::size_t limit,
                                   std::vector<const Primitive*>& out) const {
    for (const Primitive* p : unbounded_)
        if (!(shadowRay && p->noShadow) && volume.mayMeetUnbounded(*p)) {
            out.push_back(p);
            if (out.size() > limit) return false;
        }
    if (nodes_.empty()) return true;
    const Aabb bounds = volume.bounds();
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[stack[--top]];
        if (!bounds.overlaps(n.box) || !volume.mayMeetBall(n.ballCentre, n.ballRadius)) continue;
        if (n.left < 0) {
            for (int i = n.first; i < n.first + n.count; ++i) {
                const Primitive* p = ordered_[i];
                if ((shadowRay && p->noShadow) || !mayMeetObject(volume, bounds, *p)) continue;
                out.push_back(p);
                if (out.size() > limit) return false;
            }
        } else if (top + 2 <= 128) {
            stack[top++] = n.right;
            stack[top++] = n.left;
        } else {
            return false; // deeper than the stack: no proof
        }
    }
    return true;
}

} // namespace pencil::exact
