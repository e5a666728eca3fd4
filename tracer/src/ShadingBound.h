#pragma once
// How far the light a surface reflects can move when the shaded point moves by up to dp and
// the normal by up to dn (the colour error of a paraxial hit, pencil-math: "Colour error follows
// from the hit-point error times the shading gradient"). The shading (ExactTracer's lighting)
// accumulates the bound beside its value when given a ShadingUncertainty: each of POV-Ray's
// lighting terms (spotlight cone, distance fade, diffuse with brilliance, phong, specular,
// metallic tint) is monotone in one cosine or distance, whose change is bounded by the
// geometric bounds, and the changes of products are bounded term by term. Gates that switch a
// term off (the light behind the surface, the phong cut-off) count the whole term where they
// could switch. An enclosure, not a first-order estimate.
#include "pencil/parser/Scene.h"

namespace pencil::pencils {

struct ShadingUncertainty {
    double pointError = 0, normalError = 0; // input: |dp|, |dn| bounds
    double directionError = 0;              // input: |dd|, the viewing direction's (a shared sample)
    Rgb bound = Rgb::Zero();                // output: |lighting(exact) - lighting(given)| per channel
    bool ok = true;                         // false: no useful bound (the caller traces exactly)
};

// An upper bound of |c'^s - c^s| for |c' - c| <= delta, given v = c^s (c > 0, s > 0), using
// e^y - 1 <= y + y^2 (y <= 1) and Bernoulli's inequality instead of further powers where the
// change is small.
double powerVariation(double c, double v, double s, double delta);

// Whether the bound's premises hold for a light and a finish: each term monotone in its one
// cosine or distance the way powerVariation and attenuationVariation assume. POV-Ray accepts
// negative exponents and fade distances, which turn them around (a spot factor cos^t falling
// toward the axis, a negative fade, a highlight growing away from the mirror direction); no
// bound is given for those, and their points are traced exactly.
bool monotoneTerms(const LightSource& light, const Finish& finish);

// An upper bound of the change of a light's attenuation (spot cone and distance fade) when
// the cosine to its axis moves by up to dCos and the distance by up to dDistance.
double attenuationVariation(const LightSource& light, double cosSpot, double distance, double dCos, double dDistance);

} // namespace pencil::pencils
