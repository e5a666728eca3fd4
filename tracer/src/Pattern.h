#pragma once
// Pattern pigments and the sky_sphere as POV-Ray 3.7 evaluates them (pigment.cpp
// Compute_Pigment, pattern.cpp Evaluate_TPat and the patterns, warps.cpp Warp_EPoint,
// trace.cpp ComputeSky), re-derived. No allocation, no virtual dispatch: a switch over the kind.
#include "pencil/parser/Scene.h"

namespace pencil::patterns {

// The pigment's colour at a point in the space its transform starts from (world space for
// an object's pigment, the warped parent space for a pigment_map entry).
Colour pigmentColour(const Pigment& pigment, const Vec3& point);
// The pattern's value in [0, 1] (0, 1, 2 for the tiled patterns) at a point of pattern space
// (after transforms and turbulence), with frequency, phase and wave applied.
double patternValue(const Pigment& pigment, const Vec3& p);
// What a ray that meets nothing brings back with a sky_sphere: its pigments layered (the
// last nearest the eye) at the ray direction, over the background colour (already
// pre-multiplied by its transmit). `legacy`: POV-Ray's rule for scenes before version 3.7.
Rgb skyColour(const SkySphere& sky, const Vec3& direction, const Rgb& background, bool legacy);

} // namespace pencil::patterns
