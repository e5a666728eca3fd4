#pragma once
// Exact (one ray per pixel) ray tracing with POV-Ray 3.7's shading rules: ambient, diffuse,
// brilliance, phong, specular, metallic; point, spot and parallel lights with fade; shadows
// through filter/transmit; reflection (plain, falloff, fresnel, metallic, exponent,
// conserve_energy); refraction with the interior stack, total internal reflection and fade.
#include "Fog.h"
#include "NormalPattern.h"
#include "Pattern.h"
#include "SceneGeometry.h"
#include "ShadingBound.h"

#include <algorithm>
#include <array>
#include <cstdint>

namespace pencil::exact {

// The interiors a ray is inside, innermost last (POV-Ray's ray interior list).
struct InteriorStack {
    std::array<const Interior*, 16> items; // [0, size) in use; the rest is never read
    int size = 0;
    // Stacks are copied into every secondary ray: copies move the entries in use only (all 16
    // slots, and zeroing them, were most of the cost of a response).
    InteriorStack() = default;
    InteriorStack(const InteriorStack& o) : size(o.size) { std::copy_n(o.items.begin(), o.size, items.begin()); }
    InteriorStack& operator=(const InteriorStack& o) {
        size = o.size;
        std::copy_n(o.items.begin(), o.size, items.begin());
        return *this;
    }
    bool empty() const { return size == 0; }
    const Interior* back() const { return items[size - 1]; }
    bool contains(const Interior* i) const {
        for (int k = 0; k < size; ++k)
            if (items[k] == i) return true;
        return false;
    }
    void push(const Interior* i) {
        if (size < static_cast<int>(items.size())) items[size++] = i;
    }
    bool remove(const Interior* i) {
        for (int k = size - 1; k >= 0; --k)
            if (items[k] == i) {
                for (int j = k; j + 1 < size; ++j) items[j] = items[j + 1];
                --size;
                return true;
            }
        return false;
    }
};

// A ray a surface sends on (reflection, refraction, the mirror ray of total internal
// reflection, or a ray continued unbent through a surface of equal ior), with what its colour
// is multiplied by: result += coefficient * colour^(1/exponent).
struct SecondaryRay {
    enum class Kind : std::uint8_t { Reflection, Refraction, InternalReflection, Continued };
    Kind kind = Kind::Reflection;
    Ray ray;
    double weight = 1;
    int level = 0;
    bool continued = false;
    InteriorStack interiors;
    Rgb coefficient = Rgb::Ones();
    double exponent = 1; // reflection exponent E: the colour is raised to 1/E
};

// What a surface gives at one hit: its own light (ambient, emission, the lights) and the rays
// it sends on; the colour is `local` plus each secondary ray's term (combine()).
struct SurfaceResponse {
    Rgb local = Rgb::Zero();
    // With ShadowHints::skipLights: what the light received is multiplied by, and the pigment
    // and transparency factor that ExactTracer::lights needs to add the lights itself.
    Rgb albedo = Rgb::Zero();
    Colour pigment;
    double att = 1.0;
    std::array<SecondaryRay, 2> rays;
    int count = 0;
};

// What a caller already knows about lights and shadows at a hit: lights whose shadow volume
// holds no occluder (bit i: light i; those need no shadow ray), lights that cannot reach it at
// all, and, for the others, a list that holds every object a shadow ray could meet (searched
// instead of the whole scene), or null.
struct ShadowHints {
    std::uint64_t clearLights = 0;
    std::uint64_t culledLights = 0; // lights known to give nothing here (outside a spotlight's cone)
    const std::vector<const Primitive*>* occluders = nullptr;
    // Lights whose shadow rays meet one transparent object and nothing else, each crossing
    // its surface once, or twice where crossedTwice says so, at points that let through
    // crossedFilters[light] (zero where that is too little to count): the caller's proof
    // (Departure.h's crossesOnce, PencilVolume.h's crossesTwice), standing in for shadow().
    std::uint64_t crossedLights = 0, crossedTwice = 0;
    const Rgb* crossedFilters = nullptr; // by light
    // The caller adds the lights' part itself (LinearLighting): respond leaves it out of `local`
    // and gives the albedo it multiplies instead. Only for one-layer textures with a diffuse
    // finish of brilliance 1 and no highlights, where that part is albedo * sum of the lights.
    bool skipLights = false;
};

// One texture layer's terms at a point before its lights (ComputeLightedTexture): the pigment,
// the layer's own light (ambient and emission), the albedo its lights are multiplied by
// (diffuse, for brilliance 1), its reflectivity and what scales its reflection ray's weight.
struct LayerTerms {
    Colour pigment;
    Rgb local = Rgb::Zero(), albedo = Rgb::Zero(), reflec = Rgb::Zero();
    double att = 1.0, reflectionScale = 0.0;
};

// What a surface of this pigment colour lets through: (r f + t, g f + t, b f + t).
Rgb transmitted(const Colour& c);

// The pigment's colour at a world point (solid colour or a pattern, Pattern.h).
Colour pigmentAt(const Pigment& pigment, const Vec3& point);

// The cosines of a spotlight's radius and falloff angles.
struct SpotCosines {
    double radius = 0, falloff = 0;
};

class ExactTracer {
public:
    ExactTracer(const Scene& scene, const SceneGeometry& geometry);

    // The interiors a camera ray starting at `origin` is inside (POV-Ray's
    // InitRayContainerState): every top-level object with an interior whose box and inside
    // test hold the point, in scene order. Empty in most scenes, at the cost of one test.
    // `held`: scratch space (the objects whose boxes hold the point).
    InteriorStack containing(const Vec3& origin, std::vector<const Primitive*>& held) const;

    // POV-Ray's TraceRay: black past max_trace_level or below adc_bailout.
    Rgb trace(const Ray& ray, double weight, int level, const InteriorStack& interiors, bool continued,
              RayCounters& counters, std::vector<Hit>& scratch) const;
    // The same from its nearest hit, found by the caller (a ray that meets nothing: miss()).
    Rgb traceFrom(const Hit& hit, const Ray& ray, double weight, int level, const InteriorStack& interiors,
                  bool continued, RayCounters& counters, std::vector<Hit>& scratch) const {
        return fogged(ray, interiors, hit.depth, shade(hit, ray, weight, continued ? level : level + 1, interiors, counters, scratch));
    }

    // The surface's response at a hit found for `ray` (level already counts this hit); a
    // given normal (facing the ray) replaces the primitive's own at the hit point. With an
    // uncertainty of point and normal, the lighting's bound is accumulated beside it.
    SurfaceResponse respond(const Hit& hit, const Ray& ray, double weight, int level, const InteriorStack& interiors,
                            const ShadowHints& hints, RayCounters& counters, std::vector<Hit>& scratch,
                            const Vec3* normal = nullptr, pencils::ShadingUncertainty* uncertainty = nullptr) const;
    // The lights' part of the shading that respond left out under ShadowHints::skipLights
    // (`hints` without skipLights decides shadows as respond would have).
    Rgb lights(const Hit& hit, const Ray& ray, const InteriorStack& interiors, const ShadowHints& hints,
               const SurfaceResponse& response, RayCounters& counters, std::vector<Hit>& scratch) const;
    // One layer's terms at `point` for a ray meeting it at `cosIncidence` (fresnelIor: the
    // relative ior fresnel reflection uses); respond is made of these.
    LayerTerms layerTerms(const Pigment& pigment, const Finish& finish, const Vec3& point, double cosIncidence,
                          double fresnelIor) const {
        return layerTerms(pigmentAt(pigment, point), finish, cosIncidence, fresnelIor);
    }
    // The same for the pigment's value there (known to be the same over a set of points).
    LayerTerms layerTerms(const Colour& pigment, const Finish& finish, double cosIncidence, double fresnelIor) const;
    // local + sum of coefficient * colour^(1/exponent) over the secondary rays' colours.
    static Rgb combine(const SurfaceResponse& response, const Rgb* colours);
    // One secondary ray's term: coefficient * colour^(1/exponent).
    static Rgb term(const Rgb& coefficient, double exponent, const Rgb& colour) {
        // exponent E raises the reflected colour to 1/E (POV-Ray stores the reciprocal).
        return exponent != 1.0 ? Rgb(coefficient * colour.pow(1.0 / exponent)) : Rgb(coefficient * colour);
    }

    // The colour a ray that meets nothing brings back (the scene's background), by its direction
    // so that a direction-dependent sky is evaluated exactly for every ray in both modes.
    Rgb background(const Vec3& direction) const {
        const auto& sky = scene_.settings.skySphere;
        return sky ? patterns::skyColour(*sky, direction, background_, effectiveVersion_ < 3.7) : background_;
    }
    // What a ray that meets nothing brings back: the background, through the fogs over BOUND_HUGE.
    Rgb miss(const Ray& ray, const InteriorStack& interiors) const {
        return fogged(ray, interiors, kBoundHuge, background(ray.direction));
    }
    double effectiveVersion() const { return effectiveVersion_; }

    // The scene's fogs, and whether they act on a ray inside `interiors` (POV-Ray's hollow rays).
    const SceneFog& fog() const { return fog_; }
    bool fogged(const InteriorStack& interiors) const {
        return fog_.any() && fog_.fogsInside(interiors.items.data(), interiors.size);
    }
    // A ray's colour after the fogs over its depth (kBoundHuge for a ray that meets nothing).
    Rgb fogged(const Ray& ray, const InteriorStack& interiors, double depth, const Rgb& colour) const {
        return fogged(interiors) ? fog_.terms(ray, depth).apply(colour) : colour;
    }

    // Attenuates `colour` by the objects between point and the light; false when fully blocked.
    bool shadow(const Vec3& point, const Vec3& toLight, double distance, const InteriorStack& eyeInteriors, Rgb& colour,
                const std::vector<const Primitive*>* occluders, RayCounters& counters, std::vector<Hit>& scratch) const;

private:
    const Scene& scene_;
    const SceneGeometry& geometry_;
    double effectiveVersion_;
    Rgb background_;
    SceneFog fog_;
    std::vector<SpotCosines> spotCones_; // by light
    patterns::WaveSources waves_;        // of ripples and waves

    Rgb shade(const Hit& hit, const Ray& ray, double weight, int level, const InteriorStack& interiors,
              RayCounters& counters, std::vector<Hit>& scratch) const;
    Rgb lightsAt(const Vec3& point, const Vec3& normal, const Ray& ray, const InteriorStack& interiors,
                 const ShadowHints& hints, const Colour& pigment, const Finish& finish, double att,
                 RayCounters& counters, std::vector<Hit>& scratch, pencils::ShadingUncertainty* u) const;
    Rgb lightContribution(const LightSource& light, bool clear, const ShadowHints& hints, const Vec3& point,
                          const Vec3& normal, const Ray& eye, const InteriorStack& interiors, const Colour& pigment,
                          const Finish& finish, double att, RayCounters& counters, std::vector<Hit>& scratch,
                          pencils::ShadingUncertainty* uncertainty) const;
    // The mirror ray about `normal`; with a perturbed normal, `raw` (the surface's facing
    // normal) keeps it off the surface (ComputeReflection).
    SecondaryRay reflection(const Vec3& point, const Ray& ray, const Vec3& normal, double weight, int level,
                            const InteriorStack& interiors, RayCounters& counters, const Vec3* raw = nullptr) const;
    // The refracted (or continued, or under total internal reflection the mirror) ray.
    SecondaryRay refraction(const Vec3& point, const Ray& ray, const Vec3& normal, const Interior* interior,
                            double weight, int level, const InteriorStack& interiors, RayCounters& counters,
                            const Vec3* raw = nullptr) const;
};

// The facing shading normal at a hit (inverse flag applied, turned towards the ray).
Vec3 facingNormal(const Hit& hit, const Ray& ray);
// The relative ior fresnel reflection uses at a surface of `prim` met by a ray inside
// `interiors`: inverted with respect to refraction (ComputeRelativeIOR).
double fresnelIor(const Primitive& prim, const InteriorStack& interiors);
// The Fresnel-or-falloff reflectivity of a finish at incidence cosine `cosIncidence`
// (ComputeReflectivity), and the metallic tint; `ior` is the relative ior for fresnel.
Rgb reflectivity(const Finish& finish, double cosIncidence, double ior, const Rgb& pigment);
// Spotlight cone and distance fade (Attenuate_Light) for a light at `distance` whose axis makes
// cosine `cosSpot` with the direction from the light to the point (ignored for other lights).
double lightAttenuation(const LightSource& light, double cosSpot, double distance);
// The same with the cosines of the spotlight's radius and falloff worked out beforehand (two
// cosines per call were a tenth of the lighting on a spotlit floor).
SpotCosines spotCosines(const LightSource& light);
// The spotlight's smooth step between its falloff and radius cosines (0 below low, 1 from high).
double cubicSpline(double low, double high, double pos);
double lightAttenuation(const LightSource& light, const SpotCosines& cone, double cosSpot, double distance);
// POV-Ray's empirical metallic term for a cosine, and the light colour it tints.
double metallicF(double cosine);

} // namespace pencil::exact
