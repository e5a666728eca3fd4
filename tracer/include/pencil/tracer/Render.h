#pragma once
// Rendering a parsed Scene. Exact mode traces one ray per pixel centre with POV-Ray 3.7's
// rules; pencil mode traces pencils of rays: proven topology instead of searches, hits from the
// system matrices with a per-pixel error bound, exact tracing where neither holds.
#include "pencil/parser/Scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace pencil {

struct RenderOptions {
    int width = 320, height = 240;
    int threads = 0;      // 0: all cores
    bool progress = false; // a progress bar on stderr
    // Only pixels in [x0, x1) x [y0, y1) are traced; the others stay 0 (a part of the image for
    // one job of a distributed render; parts add up to the whole).
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1; // -1: to the edge
    // Pencil mode: the largest predicted error allowed per pixel, in steps of the 8-bit output
    // (0.5: invisible in an 8-bit PNG); 0 allows no approximation (pencils still skip searches).
    double tolerance = 0.5;
};

// What pencil mode did.
struct PencilStats {
    std::uint64_t pencils = 0;          // ray sets whose topology was proven
    std::uint64_t splits = 0;           // sets split because it could not be
    std::uint64_t exactRays = 0;        // rays traced exactly (searching the scene) from small sets
    std::uint64_t surfaceHits = 0;      // rays intersected with their one proven surface
    std::uint64_t paraxialHits = 0;     // hits and normals from the system matrices, coloured with their
                                        // sub-pencil's one shading
    std::uint64_t paraxialFallbacks = 0;// predicted, but the shared bound was over the tolerance: exact on the surface
    std::uint64_t modelLitRays = 0;     // rays lit from a first-order lighting model with a bounded remainder
    std::uint64_t modelColouredRays = 0;// of those, rays of flat patches whose reflections provably meet nothing:
                                        // coloured without sending a ray on
    std::uint64_t backgroundRays = 0;   // rays of sets that provably meet nothing
    std::uint64_t shadowVolumesClear = 0, shadowVolumesBlocked = 0;
    std::uint64_t shadowVolumesCrossed = 0; // met only by one glass ball or lens, each ray crossing it
                                            // once (the one shaded) or twice (one in the way)
    std::uint64_t lightsCulled = 0;     // (set, light) pairs outside a spotlight's cone, behind every point or in
                                        // an opaque ball's umbra: not evaluated
    std::uint64_t transferMatrices = 0, surfaceMatrices = 0;
    std::uint64_t retracedPixels = 0;   // the sum of a pixel's bounds was over the tolerance: traced exactly
    void add(const PencilStats& o);
};

// What a scene uses, found before rendering (the tracer does no reflection, refraction or
// pattern work for surfaces that do not need it).
struct SceneFeatures {
    std::uint64_t objects = 0, surfaces = 0, csgObjects = 0;
    std::uint64_t transparentSurfaces = 0, refractingSurfaces = 0, reflectiveSurfaces = 0, checkerSurfaces = 0;
    std::uint64_t pointLights = 0, spotLights = 0, parallelLights = 0, shadowlessLights = 0;
};
SceneFeatures analyseScene(const Scene& scene);

struct RenderStats {
    SceneFeatures features;
    std::uint64_t cameraRays = 0, reflectionRays = 0, refractionRays = 0, shadowRays = 0;
    std::uint64_t intersectionTests = 0;
    std::uint64_t sceneSearches = 0, listSearches = 0; // nearest-hit searches: whole scene / given objects
    std::string mode = "exact";
    double tolerance = 0;
    PencilStats pencil;
    std::uint64_t nonFinitePixels = 0; // NaN or infinite results, written as 0
    double setupSeconds = 0, traceSeconds = 0;
};

// Linear RGB in row-major order, row 0 at the top, plus the predicted error bound per channel
// (all zero for exact ray tracing), both in the scene's working space. `encodeLinear` says how
// the values map to linear light for the file writer: identity for assumed_gamma 1, v^gamma for
// other assumed gammas; `noGamma` marks legacy scenes whose values are written unencoded.
struct Framebuffer {
    int width = 0, height = 0;
    std::vector<float> rgb;
    std::vector<float> error;
    // Pencil mode: per pixel, the camera pencil that proved it (0: traced exactly).
    std::vector<std::uint32_t> pencils;
    bool noGamma = false;
};

Framebuffer renderExact(const Scene& scene, const RenderOptions& options, RenderStats* stats = nullptr);
Framebuffer renderPencil(const Scene& scene, const RenderOptions& options, RenderStats* stats = nullptr);

} // namespace pencil
