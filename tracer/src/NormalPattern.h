#pragma once
// Normal perturbation as POV-Ray 3.7 computes it (normal.cpp Perturb_Normal and the normal-only
// patterns, warps.cpp Warp_Normal/UnWarp_Normal, texture.cpp Initialize_Waves), re-derived.
// A surface with a perturbed normal has no curvature matrix that describes its shading normal:
// pencil mode hits and shades its rays exactly.
#include "pencil/parser/Scene.h"

#include <vector>

namespace pencil::patterns {

// The sources of ripples and waves: number_of_waves points on the unit sphere and their
// frequencies, the same for every normal of a scene.
struct WaveSources {
    explicit WaveSources(int count);
    std::vector<Vec3> sources;
    std::vector<double> frequencies;
};

// The layer's shading normal at `point` (world space) for the raw normal `raw` (facing the
// ray): POV-Ray's Perturb_Normal, then the normalisation ComputeLightedTexture applies under
// no_bump_scale. Unit length unless the perturbation cancels the normal.
Vec3 perturbedNormal(const Normal& normal, const Vec3& raw, const Vec3& point, const WaveSources& waves);

} // namespace pencil::patterns
