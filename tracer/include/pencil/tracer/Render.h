#pragma once
// Rendering a parsed Scene. Exact mode traces one ray per pixel centre with POV-Ray 3.7's
// rules; pencil mode (next) will carry pencils of rays by system matrices.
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
    bool noGamma = false;
};

Framebuffer renderExact(const Scene& scene, const RenderOptions& options, RenderStats* stats = nullptr);

} // namespace pencil
