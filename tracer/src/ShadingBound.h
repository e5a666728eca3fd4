#pragma once
// How far the light a surface reflects can move when the shaded point moves by up to dp and
// the normal by up to dn (the colour error of a paraxial hit, pencil-math: "Colour error follows
// from the hit-point error times the shading gradient"). Each term of POV-Ray's lighting
// (spotlight cone, distance fade, diffuse with brilliance, phong, specular, metallic tint) is
// monotone in one cosine or distance, so its range over the uncertainty is the interval between
// its values at the ends of that cosine's range: an enclosure, not a first-order estimate.
// Gates that switch a term off (the light behind the surface, the phong cut-off) widen the
// interval to zero where they could switch.
#include "pencil/parser/Scene.h"

#include <vector>

namespace pencil::pencils {

struct ShadingPoint {
    Vec3 point, normal, view; // normal faces the viewer; view is the incoming ray direction
    double pointError = 0, normalError = 0;
};

// The bound on |lights(exact) - lights(predicted)| per channel for a surface whose shadows
// toward every light are known clear. False when the uncertainty is too large for the bound to
// mean anything (a light within the uncertainty of the point).
bool lightingErrorBound(const std::vector<LightSource>& lights, const Finish& finish, const Rgb& pigment, double att,
                        const ShadingPoint& at, Rgb& bound);

} // namespace pencil::pencils
