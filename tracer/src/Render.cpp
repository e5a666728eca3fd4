// The renderers' driver: camera rays at pixel centres (POV-Ray's perspective camera without
// anti-aliasing), tiles spread over the cores with oneTBB. Tiles are independent (a pencil
// never crosses a tile), so the image is bit-identical for any thread count.
#include "pencil/tracer/Render.h"

#include "CameraRay.h"
#include "ErrorBudget.h"
#include "ExactTracer.h"
#include "PencilTracer.h"

#include <algorithm>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>

#include <unistd.h>

namespace pencil {

namespace {

// The side of a camera pencil in pixels. Larger pencils fail their proofs more often and their
// working arrays outgrow the first-level cache (callgrind, 1280x960: 16 -> 8 pixels cut the
// instructions by 1.5-6 % and the L1 misses by 10-20 % on the benchmark scenes).
constexpr int kPencilTile = 8;

using Clock = std::chrono::steady_clock;

class ProgressBar {
public:
    ProgressBar(bool enabled, int total) : enabled_(enabled && ::isatty(2)), total_(total), start_(Clock::now()) {}
    void step() {
        int done = ++done_;
        if (!enabled_) return;
        std::lock_guard lock(mutex_);
        auto now = Clock::now();
        if (done != total_ && now - last_ < std::chrono::milliseconds(200)) return;
        last_ = now;
        double fraction = static_cast<double>(done) / total_;
        double elapsed = std::chrono::duration<double>(now - start_).count();
        double left = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
        int filled = static_cast<int>(fraction * 30);
        std::fprintf(stderr, "\r[%.*s%*s] %3.0f%%  %.1f s left ", filled, "==============================", 30 - filled, "",
                     fraction * 100, left);
        if (done == total_) std::fprintf(stderr, "\r%*s\r", 60, "");
        std::fflush(stderr);
    }

private:
    bool enabled_;
    int total_;
    std::atomic<int> done_{0};
    std::mutex mutex_;
    Clock::time_point start_, last_{};
};

} // namespace

namespace {
void countObject(const Object& o, SceneFeatures& f) {
    if (!o.children.empty()) {
        ++f.csgObjects;
        for (const auto& c : o.children) countObject(*c, f);
        return;
    }
    ++f.surfaces;
    if (!o.texture) return;
    const Texture& t = *o.texture;
    bool transparent = t.pigment.hasTransparency();
    f.transparentSurfaces += transparent;
    f.refractingSurfaces += transparent && o.interior && o.interior->ior != 1.0;
    f.reflectiveSurfaces += (t.finish.reflectionMax > 0).any() || (t.finish.reflectionMin > 0).any();
    f.checkerSurfaces += t.pigment.kind == Pigment::Kind::Checker;
}
} // namespace

SceneFeatures analyseScene(const Scene& scene) {
    SceneFeatures f;
    f.objects = scene.objects.size();
    for (const auto& o : scene.objects) countObject(*o, f);
    for (const auto& l : scene.lights) {
        if (l.spotlight) ++f.spotLights;
        else if (l.parallel) ++f.parallelLights;
        else ++f.pointLights;
        f.shadowlessLights += l.shadowless;
    }
    return f;
}

void PencilStats::add(const PencilStats& o) {
    pencils += o.pencils;
    splits += o.splits;
    exactRays += o.exactRays;
    surfaceHits += o.surfaceHits;
    paraxialHits += o.paraxialHits;
    paraxialFallbacks += o.paraxialFallbacks;
    modelLitRays += o.modelLitRays;
    modelColouredRays += o.modelColouredRays;
    backgroundRays += o.backgroundRays;
    shadowVolumesClear += o.shadowVolumesClear;
    shadowVolumesBlocked += o.shadowVolumesBlocked;
    shadowVolumesCrossed += o.shadowVolumesCrossed;
    lightsCulled += o.lightsCulled;
    transferMatrices += o.transferMatrices;
    surfaceMatrices += o.surfaceMatrices;
    retracedPixels += o.retracedPixels;
}

namespace {

// One driver for both modes: tiles over the cores, a camera ray per pixel centre (POV-Ray's
// perspective camera without anti-aliasing), then the scene's gamma map.
Framebuffer render(const Scene& scene, const RenderOptions& options, RenderStats* stats, bool pencilMode) {
    auto t0 = Clock::now();
    exact::SceneGeometry geometry(scene);
    exact::ExactTracer tracer(scene, geometry);
    const Settings& st = scene.settings;
    double effective = st.versionSet ? st.languageVersion : 3.62;
    const bool noGamma = !st.assumedGamma && effective < 3.7;
    const double gamma = st.assumedGamma.value_or(1.0);
    pencils::ErrorBudget budget(options.tolerance, gamma, noGamma);
    pencils::PencilTracer pencilTracer(scene, geometry, tracer, budget, options.tolerance > 0.0);
    auto t1 = Clock::now();

    Framebuffer fb;
    fb.width = options.width;
    fb.height = options.height;
    fb.noGamma = noGamma;
    const std::size_t pixels = static_cast<std::size_t>(fb.width) * fb.height;
    fb.rgb.assign(pixels * 3, 0.0f);
    fb.error.assign(pixels * 3, 0.0f); // exact ray tracing: no approximation error
    if (pencilMode) fb.pencils.assign(pixels, 0);

    std::unique_ptr<tbb::global_control> limit;
    if (options.threads > 0)
        limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, options.threads);

    const Camera& cam = scene.camera;
    // Pencil mode: each tile is one camera pencil, split where its topology cannot be proven.
    const int kTile = pencilMode ? kPencilTile : 32;
    const int tilesX = (fb.width + kTile - 1) / kTile, tilesY = (fb.height + kTile - 1) / kTile;
    ProgressBar progress(options.progress, tilesX * tilesY);
    tbb::enumerable_thread_specific<pencils::PencilContext> contexts;
    std::atomic<std::uint64_t> nonFinite{0};

    const int rx0 = std::max(0, options.x0), ry0 = std::max(0, options.y0);
    const int rx1 = options.x1 < 0 ? fb.width : std::min(fb.width, options.x1);
    const int ry1 = options.y1 < 0 ? fb.height : std::min(fb.height, options.y1);
    const exact::CameraRays cameraRays(cam, fb.width, fb.height);
    auto store = [&](int px, int py, const Rgb& colour, const Rgb& error) {
        std::size_t at = (static_cast<std::size_t>(py) * fb.width + px) * 3;
        for (int k = 0; k < 3; ++k) {
            if (std::isfinite(colour[k]) && std::isfinite(error[k])) {
                fb.rgb[at + k] = static_cast<float>(colour[k]);
                fb.error[at + k] = pencils::storedBound(error[k]);
            } else {
                fb.rgb[at + k] = 0.0f;
                ++nonFinite;
            }
        }
    };
    tbb::parallel_for(0, tilesX * tilesY, [&](int tile) {
        pencils::PencilContext& ctx = contexts.local();
        int tx = tile % tilesX, ty = tile / tilesX;
        const int xa = std::max(rx0, tx * kTile), xb = std::min(rx1, (tx + 1) * kTile);
        const int ya = std::max(ry0, ty * kTile), yb = std::min(ry1, (ty + 1) * kTile);
        if (xa >= xb || ya >= yb) {
            progress.step();
            return;
        }
        // The interiors camera rays start in (PencilContext::start).
        auto startOf = [&](const Vec3& origin) -> const exact::InteriorStack& {
            if (!(origin == ctx.startOrigin)) {
                ctx.startOrigin = origin;
                ctx.start = tracer.containing(origin, ctx.startHeld);
            }
            return ctx.start;
        };
        if (!pencilMode) {
            for (int py = ya; py < yb; ++py)
                for (int px = xa; px < xb; ++px) {
                    exact::Ray ray;
                    if (!cameraRays.at(px, py, ray)) { // outside the projection: black, as POV-Ray
                        store(px, py, Rgb::Zero(), Rgb::Zero());
                        continue;
                    }
                    ++ctx.rays.camera;
                    store(px, py, tracer.trace(ray, 1.0, 0, startOf(ray.origin), false, ctx.rays, ctx.scratch),
                          Rgb::Zero());
                }
            progress.step();
            return;
        }
        // The whole tile is one camera pencil even where the region cuts it, so that a part of
        // the image is bit-identical to the same pixels of the whole.
        // In 4x4 blocks (the paraxial sub-pencils), row by row within each.
        std::vector<pencils::PencilRay>& rays = ctx.tileRays; // reused: fresh vectors per tile missed the cache
        rays.clear();
        const int xEnd = std::min(fb.width, (tx + 1) * kTile), yEnd = std::min(fb.height, (ty + 1) * kTile);
        for (int by = ty * kTile; by < yEnd; by += 4)
            for (int bx = tx * kTile; bx < xEnd; bx += 4)
                for (int py = by; py < std::min(yEnd, by + 4); ++py)
                    for (int px = bx; px < std::min(xEnd, bx + 4); ++px) {
                        exact::Ray ray;
                        if (cameraRays.at(px, py, ray)) {
                            rays.push_back(pencils::PencilRay{ray, 1.0, static_cast<int>(rays.size()), px, py, Rgb::Ones()});
                        } else if (px >= xa && px < xb && py >= ya && py < yb) {
                            store(px, py, Rgb::Zero(), Rgb::Zero()); // outside the projection: black
                        }
                    }
        ctx.rays.camera += rays.size();
        ctx.pencilIds = fb.pencils.data();
        ctx.imageWidth = fb.width;
        // Pencil ids: unique per tile, so that the picture does not depend on the threads.
        ctx.nextPencilId = static_cast<std::uint32_t>(tile) * 1024u + 1u;
        std::vector<Rgb>& colour = ctx.tileColour;
        std::vector<Rgb>& error = ctx.tileError;
        colour.resize(rays.size());
        error.resize(rays.size());
        // The tracer reorders the set; each ray keeps its pixel and slot, which is all the loop
        // below reads.
        // The camera rays start inside the objects that hold their origins (one stack per set:
        // a tile whose rays start inside different objects, as an orthographic camera's may
        // across a surface, is traced ray by ray).
        const exact::InteriorStack start = rays.empty() ? exact::InteriorStack{} : startOf(rays[0].ray.origin);
        bool oneStart = true;
        for (const pencils::PencilRay& r : rays) {
            if (r.ray.origin == rays[0].ray.origin) continue; // one eye point: the same start
            const exact::InteriorStack& s = startOf(r.ray.origin);
            if (s.size != start.size || !std::equal(s.items.begin(), s.items.begin() + s.size, start.items.begin())) {
                oneStart = false;
                break;
            }
        }
        if (oneStart) {
            pencilTracer.trace(rays, 0, start, false, nullptr, true, colour.data(), error.data(), ctx);
        } else {
            for (const pencils::PencilRay& r : rays) {
                colour[r.slot] = tracer.trace(r.ray, 1.0, 0, startOf(r.ray.origin), false, ctx.rays, ctx.scratch);
                error[r.slot] = Rgb::Zero();
                fb.pencils[static_cast<std::size_t>(r.py) * fb.width + r.px] = 0;
            }
        }
        for (const pencils::PencilRay& r : rays) {
            if (r.px < xa || r.px >= xb || r.py < ya || r.py >= yb) {
                fb.pencils[static_cast<std::size_t>(r.py) * fb.width + r.px] = 0;
                continue;
            }
            Rgb c = colour[r.slot], e = error[r.slot];
            // The bounds of a pixel's approximations add up; over the tolerance, trace it exactly.
            // (Below the encoding's steepest slope no value needs the per-channel test.)
            if (!((budget.surelyWithin(e.maxCoeff()) && c.isFinite().all() && e.isFinite().all()) || budget.within(c, e))) {
                c = tracer.trace(r.ray, 1.0, 0, startOf(r.ray.origin), false, ctx.rays, ctx.scratch);
                e = Rgb::Zero();
                fb.pencils[static_cast<std::size_t>(r.py) * fb.width + r.px] = 0;
                ++ctx.stats.retracedPixels;
            }
            store(r.px, r.py, c, e);
        }
        progress.step();
    });
    auto t2 = Clock::now();

    // How the working values map to linear light for the image file (POV-Ray's gamma modes);
    // an error bound e around v maps to the larger of its two sides. The map is increasing
    // (negative values pass unchanged), so [v - e, v + e] maps onto [map(v - e), map(v + e)]:
    // the lower side reaches below zero where the value can (a light of negative colour), and
    // the EXR keeps negative values.
    if (!fb.noGamma && std::abs(gamma - 1.0) > 1e-12)
        for (std::size_t i = 0; i < fb.rgb.size(); ++i) {
            double v = fb.rgb[i], e = fb.error[i];
            auto map = [gamma](double x) { return x > 0 ? std::pow(x, gamma) : x; };
            double at = map(v);
            if (e > 0) fb.error[i] = static_cast<float>(std::max(map(v + e) - at, at - map(v - e)) * (1 + 1e-6));
            fb.rgb[i] = static_cast<float>(at);
        }

    if (stats) {
        stats->features = analyseScene(scene);
        stats->mode = pencilMode ? "pencil" : "exact";
        stats->tolerance = pencilMode ? options.tolerance : 0.0;
        for (const auto& c : contexts) {
            stats->cameraRays += c.rays.camera;
            stats->reflectionRays += c.rays.reflection;
            stats->refractionRays += c.rays.refraction;
            stats->shadowRays += c.rays.shadow;
            stats->intersectionTests += c.rays.tests;
            stats->sceneSearches += c.rays.sceneSearches;
            stats->listSearches += c.rays.listSearches;
            stats->pencil.add(c.stats);
        }
        stats->nonFinitePixels = nonFinite;
        stats->setupSeconds = std::chrono::duration<double>(t1 - t0).count();
        stats->traceSeconds = std::chrono::duration<double>(t2 - t1).count();
    }
    return fb;
}

} // namespace

Framebuffer renderExact(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
    return render(scene, options, stats, false);
}

Framebuffer renderPencil(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
    return render(scene, options, stats, true);
}

} // namespace pencil
