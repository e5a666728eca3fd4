#pragma once
// Pattern pigments and the sky_sphere as POV-Ray 3.7 evaluates them (pigment.cpp
// Compute_Pigment, pattern.cpp Evaluate_TPat and the patterns, warps.cpp Warp_EPoint,
// trace.cpp ComputeSky), re-derived. No allocation, no virtual dispatch: a switch over the kind.
#include "pencil/parser/Scene.h"

#include <utility>
#include <vector>

namespace pencil::patterns {

// The pigment's colour at a point in the space its transform starts from (world space for
// an object's pigment, the warped parent space for a pigment_map entry).
Colour pigmentColour(const Pigment& pigment, const Vec3& point);
// Warp_EPoint: a point of the space the pigment's transform starts from, in pattern space
// (the inverse transform, then the classic turbulence).
Vec3 warp(const Pigment& pigment, const Vec3& point);
// Search_Blend_Map: the map's entry at or above the value and the one before it (the same
// entry at either end and on an entry's value). Entries have a float `value`, ascending.
template <class Entry> std::pair<const Entry*, const Entry*> searchBlendMap(const std::vector<Entry>& map, double value) {
    const Entry* first = map.data();
    const Entry* last = first + map.size() - 1;
    const Entry *prev, *cur;
    if (value >= last->value) {
        prev = cur = last;
    } else {
        prev = cur = first;
        while (value > cur->value) prev = cur++;
    }
    if (value == cur->value) prev = cur;
    return {prev, cur};
}
// The pattern's value in [0, 1] (0, 1, 2 for the tiled patterns) at a point of pattern space
// (after transforms and turbulence), with frequency, phase and wave applied.
double patternValue(const Pigment& pigment, const Vec3& p);
// What a ray that meets nothing brings back with a sky_sphere: its pigments layered (the
// last nearest the eye) at the ray direction, over the background colour (already
// pre-multiplied by its transmit). `legacy`: POV-Ray's rule for scenes before version 3.7.
Rgb skyColour(const SkySphere& sky, const Vec3& direction, const Rgb& background, bool legacy);

} // namespace pencil::patterns
