#include "SceneGeometry.h"

#include <algorithm>
#include <cmath>

namespace pencil::exact {

namespace {

Aabb transformedBox(const Vec3& lo, const Vec3& hi, const Transform& t) {
    Aabb b{Vec3::Constant(std::numeric_limits<double>::infinity()), Vec3::Constant(-std::numeric_limits<double>::infinity())};
    for (int i = 0; i < 8; ++i) {
        Vec3 c((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
        Vec3 p = t.point(c);
        b.min = b.min.cwiseMin(p);
        b.max = b.max.cwiseMax(p);
    }
    // A little slack: the bounds only cull, they must never cut a surface.
    Vec3 pad = (b.max - b.min).cwiseAbs() * 1e-9 + Vec3::Constant(1e-9);
    b.min -= pad;
    b.max += pad;
    return b;
}

Aabb intersectBoxes(const Aabb& a, const Aabb& b) { return Aabb{a.min.cwiseMax(b.min), a.max.cwiseMin(b.max)}; }
Aabb uniteBoxes(const Aabb& a, const Aabb& b) { return Aabb{a.min.cwiseMin(b.min), a.max.cwiseMax(b.max)}; }

// Is the linear part a rotation times a uniform scale? Then a sphere stays a sphere in world
// space, as POV-Ray keeps it (it only switches to its ellipsoid code for other matrices).
bool similarity(const Transform& t, double& scale) {
    Eigen::Matrix3d m = t.matrix.block<3, 3>(0, 0);
    Eigen::Matrix3d mtm = m.transpose() * m;
    double s2 = mtm.trace() / 3.0;
    if ((mtm - s2 * Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-12 * s2) return false;
    scale = std::sqrt(s2);
    return true;
}

} // namespace

const Primitive* SceneGeometry::build(const Object& o, bool invert, ShadowPath path) {
    store_.emplace_back();
    Primitive& p = store_.back();
    const bool inverted = o.inverse != invert;
    p.texture = o.texture.get();
    p.insideTexture = o.interiorTexture.get();
    p.interior = o.interior.get();
    // A parent's no_shadow goes to its children; a union whose children all have it has it.
    bool flag = o.noShadow || path.inherited;
    if (o.kind == ObjectKind::Union && !o.children.empty())
        flag = flag || std::all_of(o.children.begin(), o.children.end(), [](const auto& c) { return c->noShadow; });
    // A union (not a merge, not inverted into an intersection, neither clipped nor bounded,
    // not split_union off) is split, as Link_To_Frame splits it (a bounded one only with the
    // Split_Unions option, off by default): its children stand alone in the bounding
    // hierarchy, each tested with its own flag.
    const bool split = path.standsAlone && o.kind == ObjectKind::Union && !inverted && o.clippedBy.empty() &&
                       o.boundedBy.empty() && o.splitUnion;
    if (path.standsAlone && !split) path.heldFlag = flag;
    p.noShadowHit = path.heldFlag;
    p.noShadow = p.noShadowHit; // a CSG node: below, when every child's hits are skipped
    ShadowPath childPath{flag, split, path.heldFlag};
    p.inverted = inverted;
    p.split = split;
    p.opaque = (!o.texture || o.texture->opaque()) && (!o.interiorTexture || o.interiorTexture->opaque());
    p.order = order_;
    p.transform = o.transform;
    p.transformed = !o.transform.isIdentity();
    const Transform& T = o.transform;

    if (auto* s = std::get_if<SphereShape>(&o.shape)) {
        double scale;
        if (similarity(T, scale)) {
            p.kind = PrimitiveKind::Sphere;
            p.centre = T.point(s->centre);
            // The surface depends on the radius squared only; a negative radius is kept as its
            // size (for the bounds and the pencil volumes' balls).
            p.radius = std::abs(s->radius * scale);
            p.bounds = Aabb{p.centre - Vec3::Constant(p.radius * (1 + 1e-9)), p.centre + Vec3::Constant(p.radius * (1 + 1e-9))};
        } else {
            p.kind = PrimitiveKind::Ellipsoid;
            p.centre = s->centre;
            p.radius = std::abs(s->radius);
            p.bounds = transformedBox(s->centre - Vec3::Constant(p.radius), s->centre + Vec3::Constant(p.radius), T);
        }
    } else if (auto* pl = std::get_if<PlaneShape>(&o.shape)) {
        // n.x = d in object space; in world space through the inverse transpose.
        p.kind = PrimitiveKind::Plane;
        Quadric q = Quadric::plane(pl->normal, pl->distance).transformed(T);
        double len = q.b.norm();
        p.normal = q.b / len;
        p.planeD = q.c / (2.0 * len);
    } else if (auto* bx = std::get_if<BoxShape>(&o.shape)) {
        p.kind = PrimitiveKind::Box;
        p.corner1 = bx->corner1.cwiseMin(bx->corner2);
        p.corner2 = bx->corner1.cwiseMax(bx->corner2);
        p.bounds = transformedBox(p.corner1, p.corner2, T);
    } else if (auto* cy = std::get_if<CylinderShape>(&o.shape)) {
        p.kind = PrimitiveKind::Cylinder;
        p.closed = !cy->open;
        Vec3 axis = cy->cap - cy->base;
        // POV-Ray's canonical space of cones and cylinders: z along the axis, unit radius at z = 1.
        p.transform = Transform::frame(cy->base, axis, cy->radius, axis.norm()).then(T);
        p.bounds = transformedBox(Vec3(-1, -1, 0), Vec3(1, 1, 1), p.transform);
    } else if (auto* cn = std::get_if<ConeShape>(&o.shape)) {
        p.closed = !cn->open;
        Vec3 base = cn->base, apex = cn->cap;
        double rb = cn->baseRadius, ra = cn->capRadius;
        double len = (apex - base).norm();
        Vec3 axis = (apex - base) / len;
        if (std::abs(ra - rb) < kEpsilon) {
            p.kind = PrimitiveKind::Cylinder;
            p.transform = Transform::frame(base, axis, ra, len).then(T);
        } else {
            if (ra < rb) { // the bigger end at z = 1
                std::swap(base, apex);
                std::swap(rb, ra);
                axis = -axis;
            }
            double tmpf = rb * len / (ra - rb);
            Vec3 origin = base - axis * tmpf;
            double tlen = tmpf + len;
            if ((ra - rb) * len / tlen < kEpsilon) {
                p.kind = PrimitiveKind::Cylinder;
                p.transform = Transform::frame(base, axis, ra, len).then(T);
            } else {
                p.kind = PrimitiveKind::Cone;
                p.coneDist = tmpf / tlen;
                p.transform = Transform::frame(origin, axis, ra, tlen).then(T);
            }
        }
        p.bounds = transformedBox(Vec3(-1, -1, p.kind == PrimitiveKind::Cone ? p.coneDist : 0.0), Vec3(1, 1, 1),
                                  p.transform);
    } else if (auto* po = std::get_if<PolyShape>(&o.shape)) {
        p.kind = PrimitiveKind::Poly; // unbounded (POV-Ray's Poly box is infinite) unless bounded_by
        p.polyOrder = po->order;
        p.polyCoefficients = po->coefficients;
        p.sturm = po->sturm;
    } else if (auto* dc = std::get_if<DiscShape>(&o.shape)) {
        p.kind = PrimitiveKind::Disc;
        p.transform = dc->frame().then(T);
        p.hole2 = dc->holeRadius * dc->holeRadius;
        p.outer2 = dc->radius * dc->radius;
        p.bounds = transformedBox(Vec3(-dc->radius, -dc->radius, -1e-3), Vec3(dc->radius, dc->radius, 1e-3), p.transform);
    } else if (auto* tr = std::get_if<TorusShape>(&o.shape)) {
        p.kind = PrimitiveKind::Torus;
        p.radius = tr->major;
        p.minorRadius = tr->minor;
        p.sturm = tr->sturm;
        const double r = tr->major + tr->minor;
        p.bounds = transformedBox(Vec3(-r, -tr->minor, -r), Vec3(r, tr->minor, r), T);
    } else if (auto* qd = std::get_if<QuadricShape>(&o.shape)) {
        p.kind = PrimitiveKind::Quadric;
        p.quadric = Quadric::fromPovCoefficients(qd->coefficients).transformed(T);
    } else if (auto* tx = std::get_if<TextShape>(&o.shape)) {
        // POV-Ray's text is a union of one TrueType object per character, each moved to its
        // place; inverted, an intersection of inverted glyphs (as any union).
        p.kind = inverted ? PrimitiveKind::Intersection : PrimitiveKind::Union;
        Aabb b = inverted ? Aabb{} : Aabb{Vec3::Constant(INFINITY), Vec3::Constant(-INFINITY)};
        for (const Glyph& g : *tx->glyphs) {
            store_.emplace_back();
            Primitive& c = store_.back();
            c.kind = PrimitiveKind::Glyph;
            c.texture = p.texture;
            c.insideTexture = p.insideTexture;
            c.interior = p.interior;
            c.order = order_;
            c.opaque = p.opaque;
            c.inverted = inverted;
            // As build() flags a child: its own flag where the union is split, else the held one.
            c.noShadowHit = split ? flag : path.heldFlag;
            c.noShadow = c.noShadowHit;
            c.glyph = &g;
            c.glyphDepth = tx->depth;
            c.transform = Transform::translation(g.offset).then(T);
            c.transformed = true;
            // TrueType::Compute_BBox: the header's box, z within TTF_Tolerance of the faces.
            // (in glyph space, where intersectGlyph culls by it; an inverted glyph is unbounded).
            const double em = 1.0 / g.unitsPerEm;
            c.corner1 = Vec3(g.xMin * em, g.yMin * em, -1e-6);
            c.corner2 = Vec3(g.xMax * em, g.yMax * em, tx->depth + 1e-6);
            c.bounds = inverted ? Aabb{} : transformedBox(c.corner1, c.corner2, c.transform);
            containingBall(c);
            p.children.push_back(&c);
            b = inverted ? intersectBoxes(b.infinite() ? c.bounds : b, c.bounds) : uniteBoxes(b, c.bounds);
        }
        if (p.children.empty()) b = inverted ? Aabb{} : Aabb{Vec3::Zero(), Vec3::Zero()}; // an empty string
        p.bounds = b;
        p.noShadow = !p.children.empty() &&
                     std::all_of(p.children.begin(), p.children.end(), [](const Primitive* c) { return c->noShadow; });
    } else {
        // CSG. difference = intersection with the later children inverted; an inverted CSG
        // inverts its children and swaps union/merge with intersection (De Morgan), as POV-Ray.
        PrimitiveKind k = o.kind == ObjectKind::Union ? PrimitiveKind::Union
                          : o.kind == ObjectKind::Merge ? PrimitiveKind::Merge
                                                        : PrimitiveKind::Intersection;
        if (inverted) k = k == PrimitiveKind::Intersection ? PrimitiveKind::Merge : PrimitiveKind::Intersection;
        p.kind = k;
        for (std::size_t i = 0; i < o.children.size(); ++i) {
            bool childInvert = inverted != (o.kind == ObjectKind::Difference && i > 0);
            p.children.push_back(build(*o.children[i], childInvert, childPath));
        }
        p.noShadow = std::all_of(p.children.begin(), p.children.end(), [](const Primitive* c) { return c->noShadow; });
        bool first = true;
        Aabb b;
        for (const Primitive* c : p.children) {
            if (p.kind == PrimitiveKind::Intersection) {
                b = first ? c->bounds : intersectBoxes(b, c->bounds);
            } else {
                b = first ? c->bounds : uniteBoxes(b, c->bounds);
            }
            first = false;
        }
        p.bounds = b;
        for (const Primitive* c : p.children) {
            if (!c->opaque) p.opaque = false;
            if (c->insideLeaks) p.insideLeaks = p.cullByBox = true;
        }
    }
    for (const auto& clip : o.clippedBy) {
        const Primitive* c = build(*clip, false, ShadowPath{});
        p.clips.push_back(c);
        if (!c->inverted) p.bounds = intersectBoxes(p.bounds, c->bounds);
        if (c->insideLeaks && !c->inverted) p.insideLeaks = p.cullByBox = true;
    }
    if (!o.boundedBy.empty()) {
        // The bounding objects' box (the non-inverted ones'), taken as the object's own where it
        // is smaller (POV-Ray's Parse_Object_Mods) by an object in the bounding hierarchy; the
        // objects themselves are tested unless POV-Ray removed them.
        Aabb box;
        std::vector<const Primitive*> shapes;
        for (const auto& bound : o.boundedBy) {
            const Primitive* b = build(*bound, false, ShadowPath{});
            shapes.push_back(b);
            if (!b->inverted) box = intersectBoxes(box, b->bounds);
        }
        if (o.boundShapesTested) p.boundedBy = shapes;
        auto volume = [](const Aabb& a) { return (a.max - a.min).cwiseMax(0.0).prod(); };
        if (path.standsAlone && volume(box) < volume(p.bounds)) {
            p.bounds = box;
            p.boxBounded = true;
        }
    }
    if (p.kind == PrimitiveKind::Disc || ((p.kind == PrimitiveKind::Cone || p.kind == PrimitiveKind::Cylinder) && !p.closed))
        p.insideLeaks = true;
    // A quadric whose inside is an ellipsoid gets its box (POV-Ray's own box is unbounded for
    // rotated ones; a box that holds the whole inside culls no hit, so the image is the same),
    // after the bounded_by choice above, which compares with POV-Ray's box.
    if (p.kind == PrimitiveKind::Quadric && !p.boxBounded) {
        Aabb box;
        if (p.quadric.insideBox(kEpsilon, box.min, box.max)) p.bounds = intersectBoxes(p.bounds, box);
    }
    if (p.inverted && p.kind != PrimitiveKind::Union && p.kind != PrimitiveKind::Merge &&
        p.kind != PrimitiveKind::Intersection)
        p.bounds = Aabb{}; // an inverted primitive's surface is bounded, but keep culling conservative
    containingBall(p);
    return &p;
}

namespace {

// The least ball known to hold the intersection of two balls (c1, r1) and (c2, r2), or
// infinite if they do not meet. Where the spheres meet in a circle (radius a, centre m, at x1
// from c1 along the line of centres), the lens is two caps on that circle; a cap whose ball's
// centre lies behind its base (x1 >= 0 for the first, x1 <= d for the second) is within a of
// m: a point at height z over the base, off the axis by rho, has rho^2 + z^2 <=
// r1^2 - (x1 + z)^2 + z^2 = a^2 - 2 x1 z <= a^2. Else the smaller ball holds it.
void lensBall(const Vec3& c1, double r1, const Vec3& c2, double r2, Vec3& centre, double& radius) {
    const double d = (c2 - c1).norm();
    centre = r1 <= r2 ? c1 : c2;
    radius = std::min(r1, r2);
    if (d >= r1 + r2) { // apart or touching: at most a point in common, held by either ball
        return;
    }
    if (d <= std::abs(r1 - r2) || !(d > 0.0)) return; // one inside the other: the smaller
    const double x1 = (d * d + r1 * r1 - r2 * r2) / (2.0 * d);
    const double a2 = r1 * r1 - x1 * x1;
    if (x1 < 0.0 || x1 > d || !(a2 > 0.0)) return;
    const double a = std::sqrt(a2);
    if (a < radius) {
        centre = c1 + (x1 / d) * (c2 - c1);
        radius = a;
    }
}

} // namespace

void SceneGeometry::containingBall(Primitive& p) {
    if (p.plainSphere()) {
        p.ballCentre = p.centre;
        p.ballRadius = p.radius * (1 + 1e-9);
        return;
    }
    if (!p.bounds.infinite()) {
        p.ballCentre = 0.5 * (p.bounds.min + p.bounds.max);
        p.ballRadius = 0.5 * (p.bounds.max - p.bounds.min).norm();
    }
    if (p.kind != PrimitiveKind::Intersection) return;
    // Every pair of plain spheres among the children holds the whole intersection (clips and
    // bounded_by only take from it). The ball is grown by a relative margin for rounding.
    for (std::size_t i = 0; i < p.children.size(); ++i)
        for (std::size_t j = i + 1; j < p.children.size(); ++j) {
            const Primitive& a = *p.children[i];
            const Primitive& b = *p.children[j];
            if (!a.plainSphere() || !b.plainSphere()) continue;
            Vec3 c;
            double r;
            lensBall(a.centre, a.radius, b.centre, b.radius, c, r);
            r = r * (1 + 1e-9) + 1e-9 * (c.cwiseAbs().maxCoeff() + a.radius + b.radius);
            if (r < p.ballRadius) {
                p.ballCentre = c;
                p.ballRadius = r;
            }
        }
}

void SceneGeometry::boxesHolding(const Vec3& point, std::vector<const Primitive*>& out) const {
    out.clear();
    auto holds = [&](const Aabb& b) { return (b.min.array() <= point.array()).all() && (point.array() <= b.max.array()).all(); };
    for (const Primitive* p : unbounded_)
        if (p->interior && holds(p->bounds)) out.push_back(p);
    if (!nodes_.empty()) {
        int stack[128]; // as traverse's: the median-split hierarchy is far shallower
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& n = nodes_[stack[--top]];
            if (!holds(n.box)) continue;
            if (n.left < 0) {
                for (int i = n.first; i < n.first + n.count; ++i)
                    if (ordered_[i]->interior && holds(ordered_[i]->bounds)) out.push_back(ordered_[i]);
            } else if (top + 2 <= 128) {
                stack[top++] = n.left;
                stack[top++] = n.right;
            }
        }
    }
    std::sort(out.begin(), out.end(), [](const Primitive* a, const Primitive* b) { return a->order < b->order; });
}

SceneGeometry::SceneGeometry(const Scene& scene) {
    std::vector<const Primitive*> bounded;
    for (const auto& o : scene.objects) {
        // A sphere of negative radius on its own (not in CSG, not made an ellipsoid) is never
        // met in POV-Ray 3.7: its bounding box comes out inside out and culls every ray,
        // shadow rays too. Inside CSG or transformed into an ellipsoid it is drawn.
        if (const auto* s = std::get_if<SphereShape>(&o->shape); s && o->children.empty() && s->radius < 0.0) {
            double scale;
            if (similarity(o->transform, scale)) {
                ++order_;
                continue;
            }
        }
        const Primitive* p = build(*o, false, ShadowPath{});
        addToHierarchy(*p, bounded);
    }
    ordered_ = std::move(bounded);
    for (const Primitive& p : store_) opaqueShadows_ = opaqueShadows_ && p.opaque;
    if (!ordered_.empty()) buildBvh(0, static_cast<int>(ordered_.size()));
}

void SceneGeometry::addToHierarchy(const Primitive& p, std::vector<const Primitive*>& bounded) {
    if (p.split) { // its children in its place, in their order (POV-Ray links each to the frame)
        for (const Primitive* c : p.children) addToHierarchy(*c, bounded);
        return;
    }
    // Every primitive of it (store_ owns them all) belongs to it and takes its place in the scene.
    auto own = [&](auto&& self, const Primitive& q) -> void {
        Primitive& m = const_cast<Primitive&>(q);
        m.top = &p;
        m.order = order_;
        for (const Primitive* c : q.children) self(self, *c);
        for (const Primitive* c : q.clips) self(self, *c);
        for (const Primitive* c : q.boundedBy) self(self, *c);
    };
    own(own, p);
    // Tested only for rays that meet its box, as bounded_by's box is (Primitive::intersect).
    if (p.cullByBox) const_cast<Primitive&>(p).boxBounded = true;
    ++order_;
    if (p.bounds.infinite()) unbounded_.push_back(&p);
    else bounded.push_back(&p);
}

int SceneGeometry::buildBvh(int first, int count) {
    int index = static_cast<int>(nodes_.size());
    nodes_.push_back(Node{});
    Aabb box = ordered_[first]->bounds;
    for (int i = first + 1; i < first + count; ++i) box = uniteBoxes(box, ordered_[i]->bounds);
    nodes_[index].box = box;
    nodes_[index].ballCentre = 0.5 * (box.min + box.max);
    nodes_[index].ballRadius = 0.5 * (box.max - box.min).norm();
    if (count <= 2) {
        nodes_[index].first = first;
        nodes_[index].count = count;
        return index;
    }
    // Median split along the widest axis of the centres.
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (int i = first; i < first + count; ++i) {
        Vec3 c = (ordered_[i]->bounds.min + ordered_[i]->bounds.max) * 0.5;
        lo = lo.cwiseMin(c);
        hi = hi.cwiseMax(c);
    }
    int axis;
    (hi - lo).maxCoeff(&axis);
    auto begin = ordered_.begin() + first;
    std::nth_element(begin, begin + count / 2, begin + count, [axis](const Primitive* a, const Primitive* b) {
        return a->bounds.min[axis] + a->bounds.max[axis] < b->bounds.min[axis] + b->bounds.max[axis];
    });
    int left = buildBvh(first, count / 2);
    int right = buildBvh(first + count / 2, count - count / 2);
    nodes_[index].left = left;
    nodes_[index].right = right;
    nodes_[index].axis = axis;
    return index;
}

void SceneGeometry::consider(const Primitive& p, const Ray& ray, bool shadowRay, double& closest, Hit& best,
                             bool& found, std::vector<Hit>& scratch, RayCounters& counters) const {
    if (shadowRay && p.noShadow) return;
    scratch.clear();
    p.intersect(ray, scratch, counters.tests);
    for (const Hit& h : scratch) {
        if (shadowRay && h.primitive->noShadowHit) continue;
        // Coincident surfaces: an exact tie goes to the object that comes first in the scene.
        bool better = h.depth < closest || (found && h.depth == closest && p.order < best.primitive->order);
        if (better && h.depth >= kMinIsectDepth && (!shadowRay || h.depth > kSmallTolerance)) {
            best = h;
            closest = h.depth;
            found = true;
        }
    }
}

template <class Visit>
bool SceneGeometry::traverse(const Ray& ray, const double& maxDepth, Visit visit) const {
    if (nodes_.empty()) return false;
    Vec3 inv(1.0 / ray.direction.x(), 1.0 / ray.direction.y(), 1.0 / ray.direction.z());
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[stack[--top]];
        if (!n.box.hit(ray.origin, inv, maxDepth)) continue;
        if (n.left < 0) {
            for (int i = n.first; i < n.first + n.count; ++i)
                if (visit(*ordered_[i])) return true;
        } else if (top + 2 <= 128) {
            // The nearer child first, so that its hits shorten the search of the farther one.
            bool leftFirst = ray.direction[n.axis] >= 0;
            stack[top++] = leftFirst ? n.right : n.left;
            stack[top++] = leftFirst ? n.left : n.right;
        }
    }
    return false;
}

bool SceneGeometry::nearest(const Ray& ray, double maxDepth, bool shadowRay, Hit& best, std::vector<Hit>& scratch,
                            RayCounters& counters) const {
    ++counters.sceneSearches;
    double closest = maxDepth;
    bool found = false;
    for (const Primitive* p : unbounded_) consider(*p, ray, shadowRay, closest, best, found, scratch, counters);
    traverse(ray, closest, [&](const Primitive& p) {
        consider(p, ray, shadowRay, closest, best, found, scratch, counters);
        return false;
    });
    return found;
}

bool SceneGeometry::blocks(const Primitive& p, const Ray& ray, double maxDepth, std::vector<Hit>& scratch,
                           RayCounters& counters) const {
    if (p.noShadow) return false;
    scratch.clear();
    p.intersect(ray, scratch, counters.tests);
    for (const Hit& h : scratch)
        if (!h.primitive->noShadowHit && h.depth > kSmallTolerance && h.depth >= kMinIsectDepth && h.depth < maxDepth) return true;
    return false;
}

bool SceneGeometry::occluded(const Ray& ray, double maxDepth, const std::vector<const Primitive*>* among,
                             std::vector<Hit>& scratch, RayCounters& counters) const {
    if (among) {
        ++counters.listSearches;
        for (const Primitive* p : *among)
            if (blocks(*p, ray, maxDepth, scratch, counters)) return true;
        return false;
    }
    ++counters.sceneSearches;
    for (const Primitive* p : unbounded_)
        if (blocks(*p, ray, maxDepth, scratch, counters)) return true;
    return traverse(ray, maxDepth, [&](const Primitive& p) { return blocks(p, ray, maxDepth, scratch, counters); });
}

bool SceneGeometry::nearestAmong(std::span<const Primitive* const> objects, const Ray& ray, double maxDepth,
                                 bool shadowRay, Hit& best, std::vector<Hit>& scratch, RayCounters& counters) const {
    ++counters.listSearches;
    double closest = maxDepth;
    bool found = false;
    for (const Primitive* p : objects) consider(*p, ray, shadowRay, closest, best, found, scratch, counters);
    return found;
}

} // namespace pencil::exact
