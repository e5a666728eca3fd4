#pragma once
// POV-Ray 3.7's fog (trace.cpp ComputeFog, ComputeConstantFogDepth, ComputeGroundFogDepth),
// re-derived. A ray that travels `depth` through the scene's fogs brings back
//   sum_i (1 - a_i) C_i + (prod_i a_i ((1 - f_i) + f_i C_i)) * colour,
// where a_i = max(exp(-optical depth_i / distance_i), transmit_i), C_i the fog's colour and f_i its
// filter; a ray that meets nothing counts as travelling BOUND_HUGE. Only rays whose interiors
// all belong to hollow objects are fogged (POV-Ray's hollow rays), and shadow rays are not
// (lights with media_attenuation are outside the supported set).
#include "Primitive.h"

#include <vector>

namespace pencil::exact {

// out = colour + attenuation * in.
struct FogTerms {
    Rgb attenuation = Rgb::Ones();
    Rgb colour = Rgb::Zero();
    Rgb apply(const Rgb& in) const { return colour + attenuation * in; }
};

class SceneFog {
public:
    explicit SceneFog(const Scene& scene);

    bool any() const { return !fogs_.empty(); }
    // A ray inside these interiors (innermost last) is fogged: none of them is non-hollow.
    bool fogsInside(const Interior* const* interiors, int count) const;
    // What the fogs do to a ray over `depth`.
    FogTerms terms(const Ray& ray, double depth) const;
    // Whether a depth known only within an error can be given a bound (no turbulence, and
    // every optical depth monotone in the depth).
    bool boundable() const { return boundable_; }
    // A bound on |fogged true colour - terms(ray, depth).apply(colour)| for a true colour within
    // `error` of `colour` and a true depth within `depthError` of `depth` (boundable fogs only).
    Rgb bound(const Ray& ray, double depth, double depthError, const Rgb& colour, const Rgb& error) const;

private:
    struct One {
        const Fog* fog;
        Rgb weight; // (1 - filter) + filter * colour
    };
    std::vector<One> fogs_; // in POV-Ray's order (the last fog of the file first)
    std::vector<const Interior*> solid_; // interiors of objects that are not hollow
    int noiseGenerator_ = 2;
    bool boundable_ = true;

    // a_i at `depth`, and its optical depth / distance (the exponent) within a slack.
    double attenuation(const One& f, const Ray& ray, double depth) const;
};

} // namespace pencil::exact
