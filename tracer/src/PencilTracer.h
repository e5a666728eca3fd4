#pragma once
// Pencil tracing (Shinya, Takahashi, Naito 1987) over sets of rays that share a trace level,
// an interior stack and a kind: the camera rays of a block of pixels, or the reflected or
// refracted rays those send on. For each set a conservative volume (PencilVolume) decides the
// topology: if only one object can meet any ray of the set, every ray's nearest hit is on it,
// found without searching the scene; the shadow volume of the set's hits toward each light
// decides whether shadow rays are needed at all. Rays that end on a surface which sends no
// further rays take their hit and normal from the axial ray's system matrix (ParaxialHit), with
// a bound on the colour error (ShadingBound); where that bound exceeds the tolerance, or the
// linear model cannot be trusted, the ray is intersected exactly with its one surface. Sets
// whose topology cannot be proven are split (by pixel, a quadtree over the image) down to a few
// rays, which are traced exactly.
#include "ErrorBudget.h"
#include "ExactTracer.h"
#include "ParaxialHit.h"
#include "PencilVolume.h"
#include "pencil/tracer/Render.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace pencil::pencils {

using exact::InteriorStack;
using exact::Primitive;
using exact::Ray;

struct PencilRay {
    Ray ray;
    double weight = 1;
    int slot = 0;       // where its colour goes in the caller's arrays
    int px = 0, py = 0; // its pixel, to split sets by
    Rgb path = Rgb::Ones(); // what its colour is multiplied by on the way to the pixel
};

inline const Ray& rayOf(const PencilRay& r) { return r.ray; }

// A set of rays in place: the tracer may reorder them (a split partitions its set).
using RaySet = std::span<PencilRay>;
using ConstRaySet = std::span<const PencilRay>;

// The working arrays of one level of the recursion over ray sets, kept per thread and reused
// (a set's arrays are live while its split halves and secondary rays are traced one level
// deeper).
struct PencilFrame {
    std::array<Rgb, 64> crossedFilters; // by light: what the glass crossed lets through (ShadowHints)
    struct Group { // secondary rays of one kind and interior stack, traced as one set
        exact::SecondaryRay::Kind kind;
        const Interior* interior;
        InteriorStack interiors;
        int level = 0;
        bool continued = false;
        std::vector<PencilRay> rays;
        std::vector<Rgb> colour, error;
    };
    struct Pending { // a ray waiting for its secondary rays' colours
        int slot = 0, count = 0;
        std::size_t ray = 0; // its index in the set (for the fog over its depth)
        Rgb local = Rgb::Zero(), localError = Rgb::Zero();
        std::array<Rgb, 2> coefficient;
        std::array<double, 2> exponent{};
        std::array<int, 2> group{}, index{};
    };
    std::vector<PencilRay> live;
    std::vector<const Primitive*> near, occluders, found, listed;
    std::vector<PencilRay> groupRays;         // one object's rays of a set traced exactly
    std::vector<exact::Hit> listHits;          // their hits, by ray
    std::vector<const Primitive*> listTops;    // the object each ray hit (null: none)
    std::vector<exact::Hit> hits;
    std::vector<Vec3> normals; // facing normals of the exact hits
    std::vector<ParaxialPrediction> predicted;
    std::vector<char> state;
    std::vector<double> precision;
    std::vector<std::size_t> order;
    struct SubPencil {
        std::size_t first, last, axial; // a range of `order`, and its axial ray
    };
    std::vector<SubPencil> subPencils;
    std::vector<std::size_t> members;
    std::vector<Pending> pending;
    std::vector<char> lit;                 // light from a LinearLighting model (litEnergy, litBound)
    std::vector<PencilRay> mirrored;       // a flat patch's reflected rays, by member (lightOrder)
    std::vector<Rgb> litEnergy, litBound;
    Vec3 patchCentre = Vec3::Zero(); // the flat patch's model point and a ball about it holding its hits
    double patchRadius = 0.0;
    std::vector<std::size_t> lightOrder;
    std::vector<Group> groups;
    std::size_t groupCount = 0;
};

// Per-thread counters and scratch space.
struct PencilContext {
    exact::RayCounters rays;
    PencilStats stats;
    std::vector<exact::Hit> scratch;
    // The interiors the camera rays last started in, and their origin: worked out again only
    // where the origin moves (once per thread for a camera with one eye point).
    Vec3 startOrigin = Vec3::Constant(NAN);
    InteriorStack start;
    std::vector<const Primitive*> startHeld; // scratch for ExactTracer::containing
    std::vector<std::unique_ptr<PencilFrame>> frames;
    std::size_t depth = 0;
    PencilFrame& frame() {
        while (frames.size() <= depth) frames.push_back(std::make_unique<PencilFrame>());
        return *frames[depth];
    }
    std::vector<PencilRay> tileRays; // a camera tile's rays
    std::vector<Rgb> tileColour, tileError;
    std::uint32_t* pencilIds = nullptr; // per pixel (of the image), set for camera pencils
    int imageWidth = 0;
    std::uint32_t nextPencilId = 1;
};

class CheckerGuard;

class PencilTracer {
public:
    PencilTracer(const Scene& scene, const exact::SceneGeometry& geometry, const exact::ExactTracer& tracer,
                 const ErrorBudget& budget, bool paraxial);

    // Colours and error bounds of `rays`, written to colour[ray.slot] and error[ray.slot].
    // `from`: the object the rays leave (skipped where they cannot meet it again).
    void trace(RaySet rays, int level, const InteriorStack& interiors, bool continued,
               const Primitive* from, bool camera, Rgb* colour, Rgb* error, PencilContext& ctx) const;

    const ErrorBudget& budget() const { return budget_; }

private:
    const Scene& scene_;
    const exact::SceneGeometry& geometry_;
    const exact::ExactTracer& tracer_;
    const ErrorBudget& budget_;
    bool paraxial_;

    void traceExactly(ConstRaySet rays, int level, const InteriorStack& interiors, bool continued,
                      Rgb* colour, Rgb* error, PencilContext& ctx) const;
    void split(RaySet rays, int level, const InteriorStack& interiors, bool continued,
               const Primitive* from, bool camera, Rgb* colour, Rgb* error, PencilContext& ctx) const;
    void markPencil(ConstRaySet rays, bool camera, PencilContext& ctx) const;
    // Shades `members` once at `sample` if the bound holds for all; returns the worst bound in
    // 8-bit steps (infinite where no bound could be given).
    double shareShading(const std::vector<std::size_t>& members, std::size_t sample, RaySet rays,
                        int level, const InteriorStack& interiors, const exact::ShadowHints& hints,
                        const CheckerGuard& checker, Rgb* colour, Rgb* error, PencilContext& ctx) const;
    void shadeSubPencils(RaySet rays, int level,
                         const InteriorStack& interiors, const exact::ShadowHints& hints, const CheckerGuard& checker,
                         Rgb* colour, Rgb* error, PencilContext& ctx) const;
    // No object but `surface` (if any) and `from` (if the rays leave it for good) can meet a ray
    // of the cone before depth `length`.
    bool outOfReach(const RayCone& cone, double length, const Primitive* surface, const Primitive* from,
                    ConstRaySet rays, PencilContext& ctx) const;
    // Proves that every ray's first surface is `surface` and shades them, or returns false
    // (having written nothing) when it cannot.
    // Shades rays whose hits on `surface` are in the frame's hits/state (exact or from the
    // matrices), their secondary rays traced as sets.
    // The rays (of the frame's hits) met exactly on one flat primitive from one side, into the
    // frame's lightOrder; false where they are too few for a model. `normal`: their facing normal.
    bool flatPatch(ConstRaySet rays, const Primitive*& prim, Vec3& normal, PencilContext& ctx) const;
    // Whether the reflected rays of the flat patch's members provably meet nothing (into the
    // frame's `mirrored`), or are all cut off at this level, or none are sent.
    bool reflectionsMiss(const Primitive& prim, const Primitive& surface, ConstRaySet rays, const Vec3& normal,
                         int level, PencilContext& ctx) const;
    // Marks the patch's rays that take their light from a LinearLighting model.
    void lightFromModel(const Vec3& normal, const exact::ShadowHints& hints, PencilContext& ctx) const;
    // Colours the patch's model-lit rays whose bound is within the tolerance from the model,
    // their pigment and the background their reflections meet (state 3), sending no ray on.
    void colourFromModel(const Primitive& prim, RaySet rays, const Vec3& normal, int level,
                         const InteriorStack& interiors, Rgb* colour, Rgb* error, PencilContext& ctx) const;
    void shadeHits(const Primitive& surface, RaySet rays, int level, const InteriorStack& interiors,
                   bool continued, Rgb* colour, Rgb* error, PencilContext& ctx) const;
    bool shadeOn(const Primitive& surface, const RayCone& cone, RaySet rays, int level,
                 const InteriorStack& interiors, bool continued, const Primitive* from, bool camera, Rgb* colour,
                 Rgb* error, PencilContext& ctx) const;
};

} // namespace pencil::pencils
