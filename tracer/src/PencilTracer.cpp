#include "PencilTracer.h"

#include "Departure.h"
#include "LinearLighting.h"
#include "ParaxialHit.h"
#include "PencilVolume.h"
#include "RayReach.h"
#include "ShadingBound.h"

#include <algorithm>
#include <cmath>

namespace pencil::pencils {

namespace {

using exact::Hit;
using exact::PrimitiveKind;
using exact::SecondaryRay;

// Sets this small are traced ray by ray (through the objects their cone may meet): a proof
// would cost more than it saves (callgrind, 1280x960, 8x8 camera pencils: 16 -> 32 rays cut
// 2-4 % of the instructions on the benchmark scenes).
constexpr std::size_t kExactSet = 32;
// Camera sets this small (a whole 8x8 camera pencil) whose proof failed are traced exactly.
constexpr std::size_t kExactCameraSet = 64;
// Candidate objects looked at before a set counts as too busy to prove.
constexpr std::size_t kCandidateLimit = 8, kOccluderLimit = 16;
// Objects a set traced exactly may search through (a list this long costs about a BVH search:
// callgrind, 640x480, with camera pencils traced whole, 8 against 12 cost 0.25-0.43 % less on
// the benchmark scenes, 4 and 20 more; once small groups went on from their hits, 6 and 5 cost
// 0.1-0.15 % less than 8 on csg_lenses and sphere_grid, 4 0.6 % more on sphere_grid; the
// images are within their bounds either way).
constexpr std::size_t kListLimit = 6;
// A set too busy for a list searches the whole scene ray by ray; the rays that meet one object
// this often are shaded together as a set, the others traced on one by one (callgrind,
// 640x480: sphere_grid and csg_lenses -0.7 % against all traced one by one; groups from 4
// rays cost 1 % more on sphere_grid, from 16 0.2 % more; all shaded as sets 6 % more). Of a
// set searched through its list, groups of fewer than 4 (sphere_grid -0.4 %, the others the
// same; 2: -0.1 %, 8: csg_lenses +0.2 %, 16: +0.6-1.1 %).
constexpr long kGroupMin = 8, kListGroupMin = 4;

bool convexSimple(const Primitive& p) {
    return p.unrestricted() &&
           (p.kind == PrimitiveKind::Sphere || p.kind == PrimitiveKind::Ellipsoid || p.kind == PrimitiveKind::Plane);
}

// The ray of rays[*begin..*end) nearest the mean of their directions (a sub-pencil's axial ray).
template <class It>
std::size_t nearestToMean(ConstRaySet rays, It begin, It end) {
    Vec3 mean = Vec3::Zero();
    for (It it = begin; it != end; ++it) mean += rays[*it].ray.direction;
    std::size_t best = *begin;
    double bestDot = -INFINITY;
    for (It it = begin; it != end; ++it) {
        double c = rays[*it].ray.direction.dot(mean);
        if (c > bestDot) {
            bestDot = c;
            best = *it;
        }
    }
    return best;
}

// (q - centre) . d in the sphere's own space: positive where a ray at q along d points away
// from the centre of a sphere or ellipsoid.
double outward(const Primitive& p, Vec3 q, Vec3 d) {
    if (p.kind == PrimitiveKind::Ellipsoid) {
        q = p.transform.inverse.block<3, 3>(0, 0) * q + p.transform.inverse.block<3, 1>(0, 3);
        d = p.transform.inverse.block<3, 3>(0, 0) * d;
    }
    return (q - p.centre).dot(d);
}

// Rays leaving a convex surface outward cannot meet it again (beyond the depth tolerances).
// An intersection lies inside each of its pieces that is not inverted: a ray that stays
// outside one of them never meets it (Departure.h; the lenses and the difference box of
// csg_lenses, whose rays out toward the floor and the sky were otherwise kept from their
// proofs by them).
bool departs(const Primitive& p, ConstRaySet rays) {
    if (p.kind == PrimitiveKind::Intersection)
        return std::all_of(rays.begin(), rays.end(), [&](const PencilRay& r) { return leavesIntersection(p, r.ray); });
    if (!convexSimple(p)) return false;
    if (p.kind == PrimitiveKind::Plane) return true;
    for (const PencilRay& r : rays)
        if (outward(p, r.ray.origin, r.ray.direction) <= 0.0) return false;
    return true;
}

// No ray of the set meets `p` inside the truncated cone `reach`, decided ray by ray where the
// cone only grazes it (camera rays just above the horizon, whose circular cone dips below it
// far away; pencils beside a ball's silhouette, whose cone takes in its rim; pencils of the
// floor beside a CSG object, whose ball is much larger than its pieces). A ray stays in the
// cone up to the depth where its axial coordinate reaches the cone's length (the truncation is
// axial: an oblique ray goes deeper than the length); it meets a plane once, at the depth
// Primitive::intersect computes (the same expression), anything else within the balls and
// boxes that hold its surface (mayMeet). Margins keep the answer on the safe side.
bool raysMiss(const Primitive& p, ConstRaySet rays, const RayCone& reach) {
    auto depthIn = [&](const Ray& r) -> double { // the depth at which the ray leaves the truncated cone
        const double along = r.direction.dot(reach.axis);
        if (!(along > 0.1)) return INFINITY;
        const double t = (reach.length - (r.origin - reach.apex).dot(reach.axis)) / along;
        return t * (1.0 + 1e-9) + 1e-9 * (1.0 + reach.length);
    };
    if (p.kind == PrimitiveKind::Plane) {
        if (!p.unrestricted() || p.inverted) return false;
        for (const PencilRay& r : rays) {
            const double far = depthIn(r.ray);
            double nd;
            const double t = exact::planeDepth(p, r.ray, nd);
            if (std::abs(nd) < exact::kEpsilon) continue; // parallel: Primitive::intersect finds no hit
            if (!(t < -1e-9 * (1.0 + std::abs(t)) || t > far)) return false;
        }
        return true;
    }
    for (const PencilRay& r : rays)
        if (mayMeet(p, r.ray, depthIn(r.ray))) return false;
    return true;
}

// Every hit is on the outside of a convex surface (its facing normal is the outward one), so
// that a shadow ray leaving it toward a light on that side cannot meet it again. A plane has
// no inside: a ray leaving it never returns.
// An intersection as well, each hit on one of its pieces that holds it (Departure.h): a
// shadow ray that leaves that piece outward never meets the intersection again.
bool seenFromOutside(const Primitive& p, ConstRaySet rays, const std::vector<Hit>& hits,
                     const std::vector<char>& state) {
    if (p.kind == PrimitiveKind::Intersection) {
        for (std::size_t i = 0; i < rays.size(); ++i)
            if (state[i] && !reachedFromOutside(p, hits[i], rays[i].ray)) return false;
        return true;
    }
    if (!convexSimple(p)) return false;
    if (p.kind == PrimitiveKind::Plane) return true;
    for (std::size_t i = 0; i < rays.size(); ++i)
        if (state[i] && outward(p, hits[i].point, rays[i].ray.direction) >= 0.0) return false;
    return true;
}

// Every point of the ball lies outside a spotlight's falloff cone (or behind it), where its
// attenuation is exactly zero (POV-Ray's spline is 0 below cos(falloff)).
bool outsideSpotCone(const LightSource& light, const Vec3& centre, double radius) {
    if (!light.spotlight || light.parallel || light.falloff < light.radius) return false;
    if (!(std::cos(light.radius * M_PI / 180.0) > 0.0)) return false;
    Vec3 v = centre - light.position;
    double d = v.norm();
    if (!(radius < 0.99 * d)) return false;
    Vec3 spotDir = (light.pointAt - light.position).normalized();
    double angle = std::acos(std::clamp(v.dot(spotDir) / d, -1.0, 1.0));
    double nearest = angle - std::asin(radius / d) - 1e-9;
    return nearest > std::min(light.falloff * M_PI / 180.0, M_PI / 2) + 1e-9;
}

// One texture layer, seen from either side: the only textures whose shading pencil mode bounds
// or models (the layers' reflections and transparency, and an interior texture, are left to
// exact shading).
// (A perturbed normal is not the surface's: its rays are hit and shaded exactly as well.)
bool oneLayer(const Primitive& p) {
    return p.texture && !p.texture->layered() && !p.insideTexture && !p.texture->normal;
}

// Whether some texture of the surface perturbs its normal: then the facing normal tells
// neither which lights a point turns away from nor whether it shadows itself.
bool perturbed(const Primitive& p) {
    return (p.texture && p.texture->perturbed()) || (p.insideTexture && p.insideTexture->perturbed());
}

// A surface that sends no rays on: no reflection and nothing to see through.
bool sendsNoRays(const Primitive& p) {
    if (!p.texture) return true;
    if (!oneLayer(p)) return false;
    const Finish& f = p.texture->finish;
    return (f.reflectionMax == 0.0).all() && (f.reflectionMin == 0.0).all() && !p.texture->pigment.hasTransparency();
}

// The fewest lights for which a linear model of their sum costs less than evaluating them.
constexpr std::size_t kModelMinLights = 3;

// A surface whose lit part is albedo * (sum of the lights' colour, attenuation and cosine):
// one layer seen from outside, diffuse with brilliance 1, no highlights (LinearLighting).
bool lightable(const Primitive& p) {
    if (!oneLayer(p)) return false;
    const Finish& f = p.texture->finish;
    return f.diffuse > 0.0 && f.brilliance == 1.0 && f.phong == 0.0 && f.specular == 0.0;
}

// |x^(1/E) - y^(1/E)| for y within e of x, channel by channel: the power is monotone, so its
// largest change is at one end of the range, rising for E > 0 and falling for E < 0 (where
// a range reaching zero has no bound: infinite, and the pixel is traced exactly).
Rgb exponentError(const Rgb& x, const Rgb& e, double exponent) {
    if (exponent == 1.0) return e;
    Rgb out;
    for (int k = 0; k < 3; ++k) {
        double p = 1.0 / exponent, v = std::max(x[k], 0.0);
        double at = std::pow(v, p);
        out[k] = std::max(std::abs(std::pow(v + e[k], p) - at), std::abs(at - std::pow(std::max(v - e[k], 0.0), p)));
    }
    return out;
}

// Glass that filters every shadow ray crossing it alike: transparent, one layer, a solid
// pigment, no fade (which would depend on the distance travelled inside), and hits that the
// shadow search counts (no no_shadow).
bool clearGlass(const Primitive& p) {
    return !p.opaque && !p.noShadowHit && oneLayer(p) && p.texture->pigment.kind == Pigment::Kind::Solid &&
           !(p.interior && p.interior->fadePower > 0.0 && std::abs(p.interior->fadeDistance) > exact::kEpsilon);
}

// Every exact hit's shadow ray toward a point light crosses the object it was shaded on once,
// leaving it (Departure.h), where the shading evaluates that light (its cosine kept with a
// margin); predicted hits give no answer. The object is a transparent ball or lens whose
// surfaces all let through the same, one solid pigment with no fade (`pigment`: what they let
// through). Out of line: the light loop stays lean.
[[gnu::noinline]] bool crossedOnly(const Primitive& object, const LightSource& light, ConstRaySet rays,
                                   const std::vector<Hit>& hits, const std::vector<char>& state,
                                   const std::vector<Vec3>& normals, const std::vector<double>& precision,
                                   Colour& pigment) {
    if (light.parallel) return false;
    const std::span<const Primitive* const> pieces = object.kind == PrimitiveKind::Intersection
                                                         ? std::span<const Primitive* const>(object.children)
                                                         : std::span<const Primitive* const>();
    const Primitive& first = pieces.empty() ? object : *pieces[0];
    if (!clearGlass(first)) return false;
    pigment = exact::pigmentAt(first.texture->pigment, first.centre); // solid: anywhere
    for (const Primitive* piece : pieces)
        if (!clearGlass(*piece) || !(exact::transmitted(exact::pigmentAt(piece->texture->pigment, piece->centre)) ==
                                     exact::transmitted(pigment)).all())
            return false;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        if (!state[i]) continue;
        if (state[i] != 1) return false;
        // The light's cosine under kEpsilon (less a margin) casts no shadow ray; told without
        // normalising the direction to the light.
        const Vec3 toLight = light.position - hits[i].point;
        const double along = normals[i].dot(toLight), least = exact::kEpsilon - 1e-12;
        if (along < 0.0 || along * along < least * least * toLight.squaredNorm()) continue;
        if (!crossesOnce(object, hits[i], precision[i], light.position)) return false;
    }
    return true;
}

} // namespace

// Whether a checker pigment is the same for every point of a surface within a radius of a
// point. On a plane those points stay in the plane, so a pigment coordinate varies only along
// the row of the pigment's inverse map projected onto the plane; the rows' lengths are worked
// out once per surface.
class CheckerGuard {
public:
    // A texture whose shading is bounded for one layer seen from one side only (layered, or
    // with an interior texture) is never shared; sendsNoRays keeps such surfaces out of
    // sub-pencils as well.
    CheckerGuard(const Pigment& pigment, const Vec3* planeNormal, bool unshared = false)
        : pigment_(pigment), unshared_(unshared) {
        if (pigment.kind == Pigment::Kind::Solid) return;
        const auto& inv = pigment.transform.inverse;
        for (int k = 0; k < 3; ++k) {
            Vec3 row = inv.block<1, 3>(k, 0).transpose();
            fullRow_[k] = row.norm();
            if (planeNormal) row -= row.dot(*planeNormal) * *planeNormal;
            row_[k] = row.norm();
        }
    }
    bool constantNear(const Vec3& point, double radius) const {
        if (unshared_) return false;
        if (pigment_.kind == Pigment::Kind::Solid) return true;
        if (pigment_.kind != Pigment::Kind::Checker) return false; // other patterns vary continuously
        // Turbulence moves the point before the cells are looked up: the edges are no longer
        // the cells' planes, and the distance below bounds nothing.
        if (pigment_.turbulence && !pigment_.turbulence->amount.isZero(0)) return false;
        const auto& inv = pigment_.transform.inverse;
        Vec3 q = inv.block<3, 3>(0, 0) * point + inv.block<3, 1>(0, 3);
        double size = point.norm();
        for (int k = 0; k < 3; ++k) {
            double r = row_[k] * radius + 1e-13 * (1.0 + std::abs(q[k]) + fullRow_[k] * size);
            double v = q[k] + exact::kEpsilon;
            double distance = std::min(v - std::floor(v), std::ceil(v) - v);
            if (distance <= r) return false;
        }
        return true;
    }

private:
    const Pigment& pigment_;
    bool unshared_ = false;
    double row_[3] = {0, 0, 0}, fullRow_[3] = {0, 0, 0};
};

PencilTracer::PencilTracer(const Scene& scene, const exact::SceneGeometry& geometry, const exact::ExactTracer& tracer,
                           const ErrorBudget& budget, bool paraxial)
    : scene_(scene), geometry_(geometry), tracer_(tracer), budget_(budget), paraxial_(paraxial) {}

void PencilTracer::traceExactly(ConstRaySet rays, int level, const InteriorStack& interiors,
                                bool continued, Rgb* colour, Rgb* error, PencilContext& ctx) const {
    // A few rays together: the objects their cone may meet hold every ray's nearest hit, so
    // each ray searches only those (or, where they are too many, the whole scene); the hits,
    // grouped by object, are shaded as a proven set would be (shadow volumes, and their
    // secondary rays traced as sets). Every hit is exact.
    if (rays.size() < 2) {
        for (const PencilRay& r : rays) {
            colour[r.slot] = tracer_.trace(r.ray, r.weight, level, interiors, continued, ctx.rays, ctx.scratch);
            error[r.slot] = Rgb::Zero();
            ++ctx.stats.exactRays;
        }
        return;
    }
    PencilFrame& f = ctx.frame();
    RayCone cone;
    std::vector<const Primitive*>& listed = f.listed;
    listed.clear();
    const bool list = coneOfRays(rays, rayOf, cone) && geometry_.objectsMeeting(cone, false, kListLimit, listed);
    const std::size_t n = rays.size();
    f.listHits.resize(n);
    f.listTops.assign(n, nullptr);
    for (std::size_t i = 0; i < n; ++i) {
        const PencilRay& r = rays[i];
        ++ctx.stats.exactRays;
        if (list ? geometry_.nearestAmong(listed, r.ray, exact::kBoundHuge, false, f.listHits[i], ctx.scratch, ctx.rays)
                 : geometry_.nearest(r.ray, exact::kBoundHuge, false, f.listHits[i], ctx.scratch, ctx.rays)) {
            f.listTops[i] = f.listHits[i].primitive->top;
        } else {
            colour[r.slot] = tracer_.miss(r.ray, interiors);
            error[r.slot] = Rgb::Zero();
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        const Primitive* top = f.listTops[i];
        if (!top) continue;
        if (std::count(f.listTops.begin() + static_cast<long>(i), f.listTops.end(), top) < (list ? kListGroupMin : kGroupMin)) {
            const PencilRay& r = rays[i]; // from its hit on, as ExactTracer::trace would go on
            colour[r.slot] = tracer_.traceFrom(f.listHits[i], r.ray, r.weight, level, interiors, continued, ctx.rays, ctx.scratch);
            error[r.slot] = Rgb::Zero();
            f.listTops[i] = nullptr;
            continue;
        }
        f.groupRays.clear();
        f.hits.clear();
        for (std::size_t j = i; j < n; ++j)
            if (f.listTops[j] == top) {
                f.groupRays.push_back(rays[j]);
                f.hits.push_back(f.listHits[j]);
                f.listTops[j] = nullptr;
            }
        f.state.assign(f.hits.size(), 1);
        f.predicted.resize(f.hits.size());
        f.subPencils.clear();
        shadeHits(*top, f.groupRays, level, interiors, continued, colour, error, ctx);
    }
}

void PencilTracer::trace(RaySet rays, int level, const InteriorStack& interiors, bool continued,
                         const Primitive* from, bool camera, Rgb* colour, Rgb* error, PencilContext& ctx) const {
    // One level deeper in the recursion for the whole of this call.
    struct Deeper {
        PencilContext& c;
        explicit Deeper(PencilContext& x) : c(x) { ++c.depth; }
        ~Deeper() { --c.depth; }
    } deeper(ctx);
    PencilFrame& f = ctx.frame();
    // TraceRay's cut-offs, ray by ray: black past max_trace_level or below adc_bailout.
    const Settings& st = scene_.settings;
    // The set itself where no ray is cut off (the usual case), else a copy of those left.
    auto cut = [&](const PencilRay& r) { return level >= st.maxTraceLevel || r.weight < st.adcBailout; };
    RaySet live = rays;
    if (std::any_of(rays.begin(), rays.end(), cut)) {
        f.live.clear();
        for (const PencilRay& r : rays) {
            if (cut(r)) {
                colour[r.slot] = Rgb::Zero();
                error[r.slot] = Rgb::Zero();
            } else {
                f.live.push_back(r);
            }
        }
        live = RaySet(f.live);
    }
    if (live.empty()) return;
    if (live.size() <= kExactSet) return traceExactly(live, level, interiors, continued, colour, error, ctx);

    RayCone cone;
    if (!coneOfRays(live, rayOf, cone)) return split(live, level, interiors, continued, from, camera, colour, error, ctx);
    // The central ray finds the surface to prove; then every other object must be out of reach.
    std::size_t central = 0;
    double best = -2.0;
    for (std::size_t i = 0; i < live.size(); ++i) {
        double c = live[i].ray.direction.dot(cone.axis);
        if (c > best) {
            best = c;
            central = i;
        }
    }
    exact::Hit hit;
    if (!geometry_.nearest(live[central].ray, exact::kBoundHuge, false, hit, ctx.scratch, ctx.rays)) {
        // Nothing along the central ray: provably nothing along any, or split.
        if (!outOfReach(cone, cone.length - cone.setBack, nullptr, from, live, ctx))
            return split(live, level, interiors, continued, from, camera, colour, error, ctx);
        markPencil(live, camera, ctx);
        for (const PencilRay& r : live) {
            colour[r.slot] = tracer_.miss(r.ray, interiors);
            error[r.slot] = Rgb::Zero();
        }
        ctx.stats.backgroundRays += live.size();
        return;
    }
    if (!shadeOn(*hit.primitive->top, cone, live, level, interiors, continued, from, camera, colour, error, ctx))
        split(live, level, interiors, continued, from, camera, colour, error, ctx);
}

void PencilTracer::markPencil(ConstRaySet rays, bool camera, PencilContext& ctx) const {
    ++ctx.stats.pencils;
    if (!camera || !ctx.pencilIds) return;
    std::uint32_t id = ctx.nextPencilId++;
    for (const PencilRay& r : rays) ctx.pencilIds[static_cast<std::size_t>(r.py) * ctx.imageWidth + r.px] = id;
}

bool PencilTracer::outOfReach(const RayCone& cone, double length, const Primitive* surface, const Primitive* from,
                              ConstRaySet rays, PencilContext& ctx) const {
    RayCone reach = cone;
    reach.length = cone.setBack + length * (1.0 + 1e-9) + 1e-9;
    std::vector<const Primitive*>& near = ctx.frame().near;
    near.clear();
    if (!geometry_.objectsMeeting(reach, false, kCandidateLimit, near)) return false;
    bool fromDeparts = from && from != surface && departs(*from, rays);
    for (const Primitive* p : near)
        if (p != surface && !(fromDeparts && p == from) && !raysMiss(*p, rays, reach)) return false;
    return true;
}

void PencilTracer::split(RaySet rays, int level, const InteriorStack& interiors, bool continued,
                         const Primitive* from, bool camera, Rgb* colour, Rgb* error, PencilContext& ctx) const {
    int x0 = rays[0].px, x1 = x0, y0 = rays[0].py, y1 = y0;
    for (const PencilRay& r : rays) {
        x0 = std::min(x0, r.px);
        x1 = std::max(x1, r.px);
        y0 = std::min(y0, r.py);
        y1 = std::max(y1, r.py);
    }
    // A camera pencil whose proof failed is traced exactly as a whole (through the objects its
    // cone may meet) rather than in halves, whose proofs fail again where its silhouette or
    // shadow runs through both (callgrind, 640x480: sphere_grid -2.1 %, the others -0.1 to
    // -0.2 %; the same for secondary sets of up to 64 rays was 0.9 % more on csg_lenses).
    if ((x0 == x1 && y0 == y1) || (camera && rays.size() <= kExactCameraSet))
        return traceExactly(rays, level, interiors, continued, colour, error, ctx);
    ++ctx.stats.splits;
    bool alongX = x1 - x0 >= y1 - y0;
    int mid = alongX ? (x0 + x1) / 2 : (y0 + y1) / 2;
    // In place (copies of the halves missed the cache at every level of the quadtree).
    auto middle = std::partition(rays.begin(), rays.end(),
                                 [&](const PencilRay& r) { return (alongX ? r.px : r.py) <= mid; });
    const auto cut = static_cast<std::size_t>(middle - rays.begin());
    trace(rays.first(cut), level, interiors, continued, from, camera, colour, error, ctx);
    trace(rays.subspan(cut), level, interiors, continued, from, camera, colour, error, ctx);
}

double PencilTracer::shareShading(const std::vector<std::size_t>& members, std::size_t sample, RaySet rays,
                                  int level, const InteriorStack& interiors, const exact::ShadowHints& hints,
                                  const CheckerGuard& checker, Rgb* colour, Rgb* error, PencilContext& ctx) const {
    // The sample's nominal hit and normal (exact for the axial ray, else from the matrices); each
    // member's true hit lies within its distance from it plus its own bound.
    PencilFrame& f = ctx.frame();
    const bool exactSample = f.state[sample] == 1;
    const Vec3 point = exactSample ? f.hits[sample].point : f.predicted[sample].point;
    const Vec3 normal = exactSample ? exact::facingNormal(f.hits[sample], rays[sample].ray) : f.predicted[sample].normal;
    double dp = 0, dn = 0, dd = 0;
    std::uint64_t fromMatrices = 0;
    for (std::size_t i : members) {
        fromMatrices += f.state[i] == 2;
        if (f.state[i] == 1) { // the axial ray, hit exactly
            dp = std::max(dp, (f.hits[i].point - point).norm());
            dn = std::max(dn, (exact::facingNormal(f.hits[i], rays[i].ray) - normal).norm());
        } else if (f.state[i] == 2) {
            const ParaxialPrediction& p = f.predicted[i];
            dp = std::max(dp, (p.point - point).norm() + p.pointError);
            dn = std::max(dn, (p.normal - normal).norm() + p.normalError);
        } else {
            return INFINITY;
        }
        dd = std::max(dd, (rays[i].ray.direction - rays[sample].ray.direction).norm());
    }
    if (!checker.constantNear(point, dp)) return INFINITY;
    ShadingUncertainty u;
    u.pointError = dp * (1 + 1e-12);
    u.normalError = dn * (1 + 1e-12);
    u.directionError = dd * (1 + 1e-12);
    const PencilRay& sr = rays[sample];
    exact::Hit at = f.hits[sample];
    at.point = point;
    Rgb local = tracer_.respond(at, sr.ray, sr.weight, level, interiors, hints, ctx.rays, ctx.scratch, &normal, &u).local;
    if (!u.ok) return INFINITY;
    double worst = 0;
    for (std::size_t i : members) {
        const Rgb& path = rays[i].path;
        for (int k = 0; k < 3; ++k)
            if (u.bound[k] > 0) worst = std::max(worst, budget_.steps(path[k] * local[k], path[k] * u.bound[k]));
    }
    if (worst > budget_.tolerance()) return worst;
    const bool fogged = tracer_.fogged(interiors);
    for (std::size_t i : members) {
        const Rgb e = f.state[i] == 1 && i == sample ? Rgb(Rgb::Zero()) : u.bound;
        colour[rays[i].slot] = local;
        error[rays[i].slot] = e;
        if (fogged) { // each ray's own fog, over its depth (exact, or within its point's error)
            const Ray& ray = rays[i].ray;
            const double depth = f.hits[i].depth;
            const exact::FogTerms t = tracer_.fog().terms(ray, depth);
            colour[rays[i].slot] = t.apply(local);
            if (f.state[i] == 1) error[rays[i].slot] = t.attenuation.abs() * e;
            else error[rays[i].slot] = tracer_.fog().bound(ray, depth, f.predicted[i].pointError * (1 + 1e-9) + 1e-12 * depth, local, e);
        }
        f.state[i] = 3;
    }
    ctx.stats.paraxialHits += fromMatrices;
    return worst;
}

void PencilTracer::shadeSubPencils(RaySet rays, int level,
                                   const InteriorStack& interiors, const exact::ShadowHints& hints,
                                   const CheckerGuard& checker, Rgb* colour, Rgb* error, PencilContext& ctx) const {
    // A sub-pencil whose rays all came from the matrices is shaded once, at its axial ray's
    // exact hit, if the shading bound for every point, normal and viewing direction of its rays
    // (their distance from the axial one plus their own bounds) is within the tolerance: the
    // colour is then shared (a piecewise-constant interpolation with a bound that covers it).
    // Where the bound is over the tolerance but not far (it grows with the distance), each 2x2
    // quarter tries with its own sample.
    PencilFrame& f = ctx.frame();
    std::vector<std::size_t>& members = f.members;
    for (const PencilFrame::SubPencil& sp : f.subPencils) {
        if (sp.last - sp.first < 4) continue;
        members.assign(f.order.begin() + static_cast<long>(sp.first), f.order.begin() + static_cast<long>(sp.last));
        double worst = shareShading(members, sp.axial, rays, level, interiors, hints, checker, colour, error, ctx);
        if (worst <= budget_.tolerance() || worst > 2.0 * budget_.tolerance()) continue;
        for (int quarter = 0; quarter < 4; ++quarter) {
            members.clear();
            for (std::size_t j = sp.first; j < sp.last; ++j) {
                std::size_t i = f.order[j];
                if (((rays[i].px >> 1 & 1) | (rays[i].py >> 1 & 1) << 1) == quarter) members.push_back(i);
            }
            if (members.size() < 2) continue;
            std::size_t sample = nearestToMean(rays, members.begin(), members.end());
            shareShading(members, sample, rays, level, interiors, hints, checker, colour, error, ctx);
        }
    }
}

bool PencilTracer::shadeOn(const Primitive& surface, const RayCone& cone, RaySet rays, int level,
                           const InteriorStack& interiors, bool continued, const Primitive* from, bool camera,
                           Rgb* colour, Rgb* error, PencilContext& ctx) const {
    const std::size_t n = rays.size();
    const Primitive* const only[] = {&surface}; // its one surface, searched without a list of its own
    if (from == &surface && departs(surface, rays)) return false;

    // A sphere: every ray must meet it (POV-Ray's half-chord test with margin) before any hit
    // is worth computing.
    if (surface.kind == PrimitiveKind::Sphere && surface.unrestricted()) {
        const double r2 = surface.radius * surface.radius;
        for (const PencilRay& r : rays) {
            Vec3 oc = surface.centre - r.ray.origin;
            double tca = oc.dot(r.ray.direction);
            if (r2 - (oc.squaredNorm() - tca * tca) <= 1e-9 * (1.0 + r2)) return false;
        }
    }

    // A bounded surface: nothing else may lie in the cone before its far side.
    bool proven = false;
    // (Not for an object tested only where rays meet its box: a ray that does gets all of its
    // hits, beyond the box too, so the ball around the box holds none of them for sure.)
    if (!surface.bounds.infinite() && !surface.boxBounded) {
        const Vec3& c = surface.ballCentre; // a ball holding the surface: every hit lies in it
        const double r = surface.ballRadius;
        double far = (c - cone.apex).dot(cone.axis) + r - cone.setBack;
        // Nothing before the far side: proven without the hits; else the hits may still be.
        proven = outOfReach(cone, std::max(far, 0.0), &surface, from, rays, ctx);
    }

    // A plane: its depth along each ray is a closed form, so prove before computing hits.
    // The depths are those Primitive::intersect computes (the same expressions), each within
    // the tolerances the nearest-hit search applies to it, so the hits are kept as they are.
    PencilFrame& f = ctx.frame();
    std::vector<Hit>& hits = f.hits;
    std::vector<char>& state = f.state; // 0 no hit, 1 exact hit, 2 predicted
    hits.resize(n);
    const bool plane = surface.kind == PrimitiveKind::Plane && surface.unrestricted();
    if (plane) {
        double farthest = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const Ray& r = rays[i].ray;
            double nd;
            const double t = exact::planeDepth(surface, r, nd);
            if (!(std::abs(nd) >= exact::kEpsilon && t >= exact::kDepthTolerance && t <= exact::kMaxDistance &&
                  t >= exact::kMinIsectDepth))
                return false;
            farthest = std::max(farthest, t);
            hits[i] = Hit{t, r.origin + t * r.direction, &surface, 0};
        }
        if (!outOfReach(cone, farthest, &surface, from, rays, ctx)) return false;
        proven = true;
    }

    // Hits: from the system matrices of small sub-pencils (4x4 pixels, each about its own
    // axial ray) where the linear model holds, else exact on the one surface.
    // Not on a plane: its exact hit costs less than a prediction, and its light is linearised
    // per set instead (LinearLighting), which a shared shading's zero-order bound cannot match.
    const bool paraxial = paraxial_ && sendsNoRays(surface) && surface.kind != PrimitiveKind::Plane &&
                          paraxialQuadric(surface).has_value();
    const double k = interiors.empty() ? 1.0 : interiors.back()->ior;
    std::vector<ParaxialPrediction>& predicted = f.predicted;
    predicted.resize(n);
    state.assign(n, 0);
    auto exactHit = [&](std::size_t i) {
        ++ctx.stats.surfaceHits;
        state[i] = geometry_.nearestAmong(only, rays[i].ray, exact::kBoundHuge, false, hits[i], ctx.scratch, ctx.rays) ? 1 : 0;
    };
    f.subPencils.clear();
    if (paraxial) {
        std::vector<std::size_t>& order = f.order;
        order.resize(n);
        for (std::size_t i = 0; i < n; ++i) order[i] = i;
        auto block = [&](std::size_t i) { return std::make_pair(rays[i].py >> 2, rays[i].px >> 2); };
        auto byBlock = [&](std::size_t a, std::size_t b) { return block(a) < block(b); };
        if (!std::is_sorted(order.begin(), order.end(), byBlock)) std::sort(order.begin(), order.end(), byBlock);
        for (std::size_t first = 0; first < n;) {
            std::size_t last = first;
            while (last < n && block(order[last]) == block(order[first])) ++last;
            // The sub-pencil's axial ray: the one nearest its mean direction.
            const std::size_t axial = nearestToMean(rays, order.begin() + static_cast<long>(first),
                                                    order.begin() + static_cast<long>(last));
            exactHit(axial);
            ParaxialSurface model;
            bool ok = state[axial] == 1 && last - first > 1 && model.build(surface, rays[axial].ray, hits[axial], k);
            if (ok) {
                ++ctx.stats.transferMatrices;
                ++ctx.stats.surfaceMatrices;
                f.subPencils.push_back({first, last, axial});
            }
            for (std::size_t j = first; j < last; ++j) {
                std::size_t i = order[j];
                if (i == axial) continue;
                if (ok && model.predict(rays[i].ray, predicted[i])) {
                    state[i] = 2;
                    hits[i] = Hit{(predicted[i].point - rays[i].ray.origin).dot(rays[i].ray.direction), predicted[i].point,
                                  &surface, 0};
                } else {
                    exactHit(i);
                }
            }
            first = last;
        }
    } else if (plane) { // the hits above, counted as the search for each would count them
        state.assign(n, 1);
        ctx.stats.surfaceHits += n;
        ctx.rays.listSearches += n;
        ctx.rays.tests += n;
    } else {
        for (std::size_t i = 0; i < n; ++i) exactHit(i);
    }
    // Every ray must meet the surface; an unbounded one is proven now, up to the farthest hit.
    double farthest = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!state[i]) return false;
        farthest = std::max(farthest, (hits[i].point - rays[i].ray.origin).norm() +
                                          (state[i] == 2 ? predicted[i].pointError : 0.0));
    }
    if (!proven && !outOfReach(cone, farthest, &surface, from, rays, ctx)) return false;
    markPencil(rays, camera, ctx);
    shadeHits(surface, rays, level, interiors, continued, colour, error, ctx);
    return true;
}

bool PencilTracer::flatPatch(ConstRaySet rays, const Primitive*& prim, Vec3& normal, PencilContext& ctx) const {
    // Flat surfaces take no paraxial predictions, so their hits are all exact (state 1). On a
    // plane or disc the facing normal is the primitive's one normal, turned toward each ray:
    // the rays on the side of the first share it bit for bit with facingNormal.
    PencilFrame& f = ctx.frame();
    const std::size_t n = rays.size();
    std::size_t ref = 0;
    while (ref < n && f.state[ref] != 1) ++ref;
    if (ref == n) return false;
    prim = f.hits[ref].primitive;
    if (!lightable(*prim) || !(prim->kind == PrimitiveKind::Plane || prim->kind == PrimitiveKind::Disc)) return false;
    Vec3 raw = prim->normalAt(f.hits[ref]);
    if (prim->inverted) raw = -raw;
    const bool flip = raw.dot(rays[ref].ray.direction) > 0.0;
    normal = flip ? Vec3(-raw) : raw;
    std::vector<std::size_t>& members = f.lightOrder;
    members.clear();
    for (std::size_t i = ref; i < n; ++i)
        if (f.state[i] == 1 && f.hits[i].primitive == prim && (raw.dot(rays[i].ray.direction) > 0.0) == flip)
            members.push_back(i);
    return members.size() >= 4; // a model costs about as much as a few rays' lights
}

bool PencilTracer::reflectionsMiss(const Primitive& prim, const Primitive& surface, ConstRaySet rays,
                                   const Vec3& normal, int level, PencilContext& ctx) const {
    // Only the reflection is sent (an opaque pigment lets nothing through to refract), from
    // the hit along the mirror direction as ExactTracer::reflection computes it; past
    // max_trace_level every one is cut off. Otherwise the set of them must provably meet
    // nothing, as trace() proves a set that misses (the plane they leave cannot be met again;
    // a disc is not excluded from its own mirror rays, nor from its own shadow volumes).
    const Finish& finish = prim.texture->finish;
    if (prim.texture->pigment.hasTransparency()) return false;
    if ((finish.reflectionMax == 0.0).all() && (finish.reflectionMin == 0.0).all()) return true;
    if (level >= scene_.settings.maxTraceLevel) return true;
    PencilFrame& f = ctx.frame();
    f.mirrored.clear();
    for (std::size_t i : f.lightOrder) {
        const Ray& r = rays[i].ray;
        const Vec3 d = (r.direction - 2.0 * r.direction.dot(normal) * normal).normalized();
        f.mirrored.push_back(PencilRay{Ray{f.hits[i].point, d}, rays[i].weight, 0, rays[i].px, rays[i].py, rays[i].path});
    }
    RayCone cone;
    return coneOfRays(f.mirrored, rayOf, cone) &&
           outOfReach(cone, cone.length - cone.setBack, nullptr, &surface, f.mirrored, ctx);
}

void PencilTracer::lightFromModel(const Vec3& normal, const exact::ShadowHints& hints, PencilContext& ctx) const {
    // One model for the patch (at most a camera pencil's 8x8 rays), about the hit nearest the
    // centroid; its rays take their light from it and everything else (pigment, ambient, the
    // rays they send on) from their own exact hits. Sorting rays into smaller blocks cost more
    // than it won.
    PencilFrame& f = ctx.frame();
    const std::vector<std::size_t>& members = f.lightOrder;
    Vec3 centroid = Vec3::Zero();
    for (std::size_t i : members) centroid += f.hits[i].point;
    centroid /= static_cast<double>(members.size());
    std::size_t sample = members[0];
    double nearest = INFINITY;
    for (std::size_t i : members) {
        double d = (f.hits[i].point - centroid).squaredNorm();
        if (d < nearest) {
            nearest = d;
            sample = i;
        }
    }
    const Vec3 p0 = f.hits[sample].point;
    double radius2 = 0.0;
    for (std::size_t i : members) radius2 = std::max(radius2, (f.hits[i].point - p0).squaredNorm());
    f.patchCentre = p0;
    f.patchRadius = std::sqrt(radius2) * (1.0 + 1e-9) + 1e-12; // a ball about p0 holding every hit
    LinearLighting model;
    if (!model.build(scene_.lights, hints.culledLights, p0, normal, f.patchRadius)) return;
    for (std::size_t i : members) {
        f.litEnergy[i] = model.at(f.hits[i].point, f.litBound[i]);
        f.lit[i] = 1;
    }
}

void PencilTracer::colourFromModel(const Primitive& prim, RaySet rays, const Vec3& normal, int level,
                                   const InteriorStack& interiors, Rgb* colour, Rgb* error, PencilContext& ctx) const {
    // What respond, the lights and the reflection's trace would give, term for term in the
    // same order (one opaque layer, no fog): local + albedo * E + reflec * background,
    // the reflection cut off as trace() cuts it; the only approximation is E's.
    PencilFrame& f = ctx.frame();
    const Texture& texture = *prim.texture; // one layer, no interior texture (lightable)
    const Finish& finish = texture.finish;
    const std::vector<std::size_t>& members = f.lightOrder;
    const bool sent = !f.mirrored.empty() && f.mirrored.size() == members.size();
    const double ior = finish.fresnel ? exact::fresnelIor(prim, interiors) : 1.0; // as respond takes it
    const Settings& st = scene_.settings;
    // A pigment that is the same at every hit of the patch (solid, or a checker whose cell
    // edges all lie beyond the patch's ball in its plane) is looked up once: the same colour
    // each hit's own lookup returns.
    const CheckerGuard cells(texture.pigment, &normal);
    const bool uniform = cells.constantNear(f.patchCentre, f.patchRadius);
    const Colour pigment = uniform ? exact::pigmentAt(texture.pigment, f.patchCentre) : Colour{};
    for (std::size_t k = 0; k < members.size(); ++k) {
        const std::size_t i = members[k];
        if (!f.lit[i]) continue;
        const PencilRay& r = rays[i];
        const double cosIncidence = -r.ray.direction.dot(normal);
        const exact::LayerTerms t = uniform ? tracer_.layerTerms(pigment, finish, cosIncidence, ior)
                                            : tracer_.layerTerms(texture.pigment, finish, f.hits[i].point, cosIncidence, ior);
        const Rgb local = t.local + t.albedo * f.litEnergy[i];
        const Rgb bound = t.albedo.abs() * f.litBound[i];
        const Rgb pathBound = r.path.abs() * bound;
        if (!((budget_.surelyWithin(pathBound.maxCoeff()) && local.isFinite().all()) ||
              budget_.within(r.path * local, pathBound)))
            continue; // over the tolerance: shaded the usual way
        Rgb c = local;
        if ((t.reflec != 0.0).any()) {
            const double w = r.weight * t.reflectionScale; // the top layer: nothing above it filters
            const bool traced = level < st.maxTraceLevel && w >= st.adcBailout;
            if (traced && !sent) continue; // cannot happen: reflectionsMiss built them below the cut
            ++ctx.rays.reflection; // sent, as respond counts it, even where trace() cuts it off
            if (traced) {
                c += exact::ExactTracer::term(t.reflec, finish.reflectionExponent, tracer_.miss(f.mirrored[k].ray, interiors));
                ++ctx.stats.backgroundRays;
            }
        }
        colour[r.slot] = c;
        error[r.slot] = bound;
        f.state[i] = 3;
        ++ctx.stats.modelLitRays;
        ++ctx.stats.modelColouredRays;
    }
}

void PencilTracer::shadeHits(const Primitive& surface, RaySet rays, int level,
                             const InteriorStack& interiors, bool continued, Rgb* colour, Rgb* error,
                             PencilContext& ctx) const {
    const int levelHere = continued ? level : level + 1;
    const std::size_t n = rays.size();
    PencilFrame& f = ctx.frame();
    std::vector<Hit>& hits = f.hits;
    std::vector<ParaxialPrediction>& predicted = f.predicted;
    std::vector<char>& state = f.state;
    const Primitive* const only[] = {&surface}; // its one surface, searched without a list of its own
    auto exactHit = [&](std::size_t i) {
        ++ctx.stats.surfaceHits;
        state[i] = geometry_.nearestAmong(only, rays[i].ray, exact::kBoundHuge, false, hits[i], ctx.scratch, ctx.rays) ? 1 : 0;
    };

    // Shadow volumes of all shaded points toward each light.
    Vec3 centre = Vec3::Zero();
    int shaded = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (state[i]) {
            centre += hits[i].point;
            ++shaded;
        }
    exact::ShadowHints hints;
    std::vector<const Primitive*>& occluders = f.occluders;
    occluders.clear();
    bool occludersComplete = true, allClear = true;
    // The facing normals of the exact hits, worked out once for the shadow volumes and the
    // shading (facingNormal was called once per light per test and again by respond).
    std::vector<Vec3>& normals = f.normals;
    normals.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        if (state[i] == 1) normals[i] = exact::facingNormal(hits[i], rays[i].ray);
    if (shaded) {
        centre /= shaded;
        double radius = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            if (state[i]) radius = std::max(radius, (hits[i].point - centre).norm() + (state[i] == 2 ? predicted[i].pointError : 0.0));
        radius = radius * (1.0 + 1e-9) + 1e-12;
        const bool outside = seenFromOutside(surface, rays, hits, state);
        const bool bumpy = perturbed(surface);
        // How precise each exact hit is (hitPrecision), worked out where a light first needs it.
        std::vector<double>& precision = f.precision;
        bool precise = false;
        auto precisions = [&]() -> const std::vector<double>& {
            if (!precise) {
                precision.resize(n);
                for (std::size_t i = 0; i < n; ++i)
                    precision[i] = state[i] ? hitPrecision(*hits[i].primitive, rays[i].ray, hits[i].point) : INFINITY;
                precise = true;
            }
            return precision;
        };
        for (std::size_t li = 0; li < scene_.lights.size(); ++li) {
            const LightSource& light = scene_.lights[li];
            if (li < 64 && outsideSpotCone(light, centre, radius)) {
                hints.culledLights |= std::uint64_t(1) << li;
                ++ctx.stats.lightsCulled;
                continue;
            }
            // A parallel light's direction toward it, the same for every point.
            const Vec3 lightAxis = light.parallel ? Vec3(-(light.pointAt - light.position).normalized()) : Vec3::Zero();
            // The cosine of the light's angle from the facing normal at point i, and how far it
            // can move for a predicted point (its normal error, and its point error turning the
            // direction to the light).
            auto cosine = [&](std::size_t i, double& spread) {
                Vec3 toLight = light.parallel ? lightAxis : Vec3((light.position - hits[i].point).normalized());
                const Vec3& normal = state[i] == 2 ? predicted[i].normal : normals[i];
                spread = state[i] == 2 ? predicted[i].normalError +
                                             2.0 * predicted[i].pointError / (light.position - hits[i].point).norm()
                                       : 0.0;
                return normal.dot(toLight);
            };
            // Behind the surface at every point (under POV-Ray's epsilon, where the shading
            // skips the light before any shadow ray): it gives nothing to this pencil.
            if (li < 64 && !bumpy) {
                bool behind = true;
                for (std::size_t i = 0; i < n && behind; ++i) {
                    if (!state[i]) continue;
                    double spread;
                    double c = cosine(i, spread);
                    behind = c + spread + 1e-12 < exact::kEpsilon;
                }
                if (behind) {
                    hints.culledLights |= std::uint64_t(1) << li;
                    ++ctx.stats.lightsCulled;
                    continue;
                }
            }
            if (light.shadowless) continue;
            bool clear = false;
            std::vector<const Primitive*>& found = f.found;
            found.clear();
            bool complete = false;
            if (li < 64) {
                if (light.parallel) {
                    ShadowCapsule capsule{centre, lightAxis, (light.position - centre).dot(lightAxis) + radius, radius};
                    complete = geometry_.objectsMeeting(capsule, true, kOccluderLimit, found);
                } else {
                    RayCone cone;
                    if (shadowCone(light.position, centre, radius, cone))
                        complete = geometry_.objectsMeeting(cone, true, kOccluderLimit, found);
                }
                // A convex surface seen from outside does not shadow its own lit side, where the
                // exact hits are precise enough that a shadow ray cannot meet it again beyond
                // the shadow tolerance (points with n.L under POV-Ray's epsilon cast none).
                const auto self = std::find(found.begin(), found.end(), &surface);
                bool selfClear = complete && self != found.end() && outside && !bumpy;
                const std::vector<double>& held = selfClear ? precisions() : precision; // read only if selfClear
                for (std::size_t i = 0; i < n && selfClear; ++i) {
                    if (!state[i]) continue;
                    double spread;
                    double c = cosine(i, spread);
                    if (c + spread < exact::kEpsilon) continue; // casts no shadow ray
                    selfClear = held[i] / std::max(c - spread, exact::kEpsilon) < 0.1 * exact::kSmallTolerance;
                }
                if (selfClear) found.erase(self);
                clear = complete && found.empty();
            }
            // Seen from inside a glass ball or lens, it is the only occluder: each shadow ray
            // leaves it once, filtered by its one solid pigment (no fade on the way out), so
            // the shadow search's answer is known without it.
            // Beyond a glass ball from the light, wholly in its shadow and nothing else in the
            // way: each shadow ray crosses it twice, in and out (PencilVolume.h).
            Colour c;
            const bool once = !clear && complete && found.size() == 1 && found[0] == &surface && !surface.opaque &&
                              !bumpy && crossedOnly(surface, light, rays, hits, state, normals, precisions(), c);
            const bool twice = !once && !clear && complete && found.size() == 1 && found[0] != &surface &&
                               !found[0]->opaque && !light.parallel && clearGlass(*found[0]) &&
                               crossesTwice(light.position, centre, radius, *found[0]);
            if (twice) c = exact::pigmentAt(found[0]->texture->pigment, found[0]->centre); // solid: anywhere
            if (once || twice) {
                const bool blocked = std::abs(c.filter) + std::abs(c.transmit) < scene_.settings.adcBailout;
                f.crossedFilters[li] = blocked ? Rgb(Rgb::Zero()) : exact::transmitted(c);
                hints.crossedFilters = f.crossedFilters.data();
                hints.crossedLights |= std::uint64_t(1) << li;
                if (twice) hints.crossedTwice |= std::uint64_t(1) << li;
                ++ctx.stats.shadowVolumesCrossed;
                allClear = false; // a filtered light: no bounded or modelled shading
                continue;
            }
            // Wholly in an opaque ball's umbra: the light gives nothing to this pencil, as if
            // behind it (callgrind, 640x480: a third of sphere_grid's shadowed floor sets).
            if (!clear && !light.parallel &&
                std::any_of(found.begin(), found.end(), [&](const Primitive* o) {
                    return o != &surface && o->opaque && !o->noShadowHit && inUmbra(light.position, centre, radius, *o);
                })) {
                hints.culledLights |= std::uint64_t(1) << li;
                ++ctx.stats.lightsCulled;
                continue;
            }
            if (clear) {
                hints.clearLights |= std::uint64_t(1) << li;
                ++ctx.stats.shadowVolumesClear;
            } else {
                allClear = false;
                ++ctx.stats.shadowVolumesBlocked;
                occludersComplete = occludersComplete && complete;
                for (const Primitive* p : found)
                    if (std::find(occluders.begin(), occluders.end(), p) == occluders.end()) occluders.push_back(p);
            }
        }
        if (occludersComplete) hints.occluders = &occluders;
    }

    // Local shading: sub-pencils that can share one shading within the tolerance, the rest
    // exactly.
    static const Pigment kNone;
    const CheckerGuard checker(surface.texture ? surface.texture->pigment : kNone,
                               surface.kind == PrimitiveKind::Plane ? &surface.normal : nullptr,
                               surface.texture && !oneLayer(surface));
    // Rays hit exactly whose surface sends rays on wait, in compact form, for those rays' colours.
    using Group = PencilFrame::Group;
    using Pending = PencilFrame::Pending;
    std::vector<Pending>& pending = f.pending;
    pending.clear();
    f.groupCount = 0;
    // Shared shading gives each ray its own fog over its predicted depth, within that depth's
    // error; a turbulent fog has no such bound, and its rays take their exact hits.
    const bool fogged = tracer_.fogged(interiors);
    if (allClear && (!fogged || tracer_.fog().boundable()))
        shadeSubPencils(rays, levelHere, interiors, hints, checker, colour, error, ctx);
    // Where every light is clear, flat patches of a diffuse surface take their light from a
    // linear model with a bounded remainder (LinearLighting) instead of evaluating each light.
    // It pays from three lights on (callgrind, 640x480: 6 lights on a matte floor -14 %
    // instructions; 2 lights, one a spotlight, on a reflecting floor +1 %).
    // Where, besides, the patch sends no ray on, or its reflections provably meet nothing, its
    // rays' whole colour follows from the model, the pigment and the background, with no ray
    // sent on: the model pays from one light on there.
    f.lit.assign(n, 0);
    const std::size_t evaluated =
        scene_.lights.size() - static_cast<std::size_t>(__builtin_popcountll(hints.culledLights));
    const Primitive* flat = nullptr;
    Vec3 flatNormal;
    if (paraxial_ && allClear && !fogged && budget_.tolerance() > 0.0 && flatPatch(rays, flat, flatNormal, ctx)) {
        f.mirrored.clear();
        const bool direct = reflectionsMiss(*flat, surface, rays, flatNormal, levelHere, ctx);
        if (direct || evaluated >= kModelMinLights) {
            f.litEnergy.resize(n);
            f.litBound.resize(n);
            lightFromModel(flatNormal, hints, ctx);
            if (direct) colourFromModel(*flat, rays, flatNormal, levelHere, interiors, colour, error, ctx);
        }
    }
    exact::ShadowHints modelHints = hints;
    modelHints.skipLights = true;
    for (std::size_t i = 0; i < n; ++i) {
        const PencilRay& r = rays[i];
        if (state[i] == 3) continue; // coloured with its sub-pencil
        if (state[i] == 2) {
            // Predicted, but its sub-pencil could not share one shading: shading it alone at
            // the predicted hit would cost more than its exact hit on the one surface.
            ++ctx.stats.paraxialFallbacks;
            exactHit(i);
            if (!state[i]) { // cannot happen for a proven prediction; stay exact if it does
                colour[r.slot] = tracer_.trace(r.ray, r.weight, level, interiors, continued, ctx.rays, ctx.scratch);
                error[r.slot] = Rgb::Zero();
                continue;
            }
            normals[i] = exact::facingNormal(hits[i], r.ray);
        }
        exact::SurfaceResponse resp = tracer_.respond(hits[i], r.ray, r.weight, levelHere, interiors,
                                                      f.lit[i] ? modelHints : hints, ctx.rays, ctx.scratch, &normals[i]);
        Rgb localError = Rgb::Zero();
        if (f.lit[i]) {
            const Rgb local = resp.local + resp.albedo * f.litEnergy[i];
            const Rgb bound = resp.albedo.abs() * f.litBound[i];
            const Rgb pathBound = r.path.abs() * bound;
            if ((budget_.surelyWithin(pathBound.maxCoeff()) && local.isFinite().all()) ||
                budget_.within(r.path * local, pathBound)) {
                resp.local = local;
                localError = bound;
                ++ctx.stats.modelLitRays;
            } else { // over the tolerance: the lights evaluated after all
                resp.local += tracer_.lights(hits[i], r.ray, interiors, hints, resp, ctx.rays, ctx.scratch);
            }
        }
        if (resp.count == 0) {
            colour[r.slot] = tracer_.fogged(r.ray, interiors, hits[i].depth, resp.local);
            error[r.slot] = localError;
            continue;
        }
        // The rays the surface sends on go to sets of one kind and one interior stack.
        Pending p;
        p.slot = r.slot;
        p.ray = i;
        p.local = resp.local;
        p.localError = localError;
        p.count = resp.count;
        const Interior* key = hits[i].primitive->interior;
        for (int k = 0; k < resp.count; ++k) {
            const SecondaryRay& sr = resp.rays[k];
            auto end = f.groups.begin() + static_cast<long>(f.groupCount);
            auto g = std::find_if(f.groups.begin(), end, [&](const Group& x) { return x.kind == sr.kind && x.interior == key; });
            if (g == end) {
                if (f.groupCount == f.groups.size()) f.groups.emplace_back();
                g = f.groups.begin() + static_cast<long>(f.groupCount++);
                g->kind = sr.kind;
                g->interior = key;
                g->interiors = sr.interiors;
                g->level = sr.level;
                g->continued = sr.continued;
                g->rays.clear();
            }
            p.group[k] = static_cast<int>(g - f.groups.begin());
            p.index[k] = static_cast<int>(g->rays.size());
            p.coefficient[k] = sr.coefficient;
            p.exponent[k] = sr.exponent;
            g->rays.push_back(PencilRay{sr.ray, sr.weight, p.index[k], r.px, r.py, r.path * sr.coefficient});
        }
        pending.push_back(p);
    }
    for (std::size_t gi = 0; gi < f.groupCount; ++gi) {
        Group& g = f.groups[gi];
        g.colour.resize(g.rays.size());
        g.error.resize(g.rays.size());
        trace(g.rays, g.level, g.interiors, g.continued, &surface, false, g.colour.data(), g.error.data(), ctx);
    }
    for (const Pending& p : pending) {
        Rgb c = p.local, e = p.localError;
        for (int k = 0; k < p.count; ++k) {
            const Group& g = f.groups[p.group[k]];
            const Rgb& child = g.colour[p.index[k]];
            c += exact::ExactTracer::term(p.coefficient[k], p.exponent[k], child);
            e += p.coefficient[k].abs() * exponentError(child, g.error[p.index[k]], p.exponent[k]);
        }
        if (fogged) { // over an exact depth: the colour's bound shrinks with the fog's attenuation
            const exact::FogTerms t = tracer_.fog().terms(rays[p.ray].ray, hits[p.ray].depth);
            c = t.apply(c);
            e = t.attenuation.abs() * e;
        }
        colour[p.slot] = c;
        error[p.slot] = e;
    }
}

} // namespace pencil::pencils
