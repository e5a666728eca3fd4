// The exact renderer's driver: camera rays at pixel centres (POV-Ray's perspective camera
// without anti-aliasing), 32x32 tiles spread over the cores with oneTBB. Pixels are independent,
// so the image is bit-identical for any thread count.
#include "pencil/tracer/Render.h"

#include "ExactTracer.h"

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

Framebuffer renderExact(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
    auto t0 = Clock::now();
    exact::SceneGeometry geometry(scene);
    exact::ExactTracer tracer(scene, geometry);
    auto t1 = Clock::now();

    Framebuffer fb;
    fb.width = options.width;
    fb.height = options.height;
    const std::size_t pixels = static_cast<std::size_t>(fb.width) * fb.height;
    fb.rgb.assign(pixels * 3, 0.0f);
    fb.error.assign(pixels * 3, 0.0f); // exact ray tracing: no approximation error

    std::unique_ptr<tbb::global_control> limit;
    if (options.threads > 0)
        limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, options.threads);

    const Camera& cam = scene.camera;
    constexpr int kTile = 32;
    const int tilesX = (fb.width + kTile - 1) / kTile, tilesY = (fb.height + kTile - 1) / kTile;
    ProgressBar progress(options.progress, tilesX * tilesY);
    tbb::enumerable_thread_specific<exact::RayCounters> counters;
    tbb::enumerable_thread_specific<std::vector<exact::Hit>> scratch;
    std::atomic<std::uint64_t> nonFinite{0};

    const int rx0 = std::max(0, options.x0), ry0 = std::max(0, options.y0);
    const int rx1 = options.x1 < 0 ? fb.width : std::min(fb.width, options.x1);
    const int ry1 = options.y1 < 0 ? fb.height : std::min(fb.height, options.y1);
    tbb::parallel_for(0, tilesX * tilesY, [&](int tile) {
        exact::RayCounters& c = counters.local();
        std::vector<exact::Hit>& s = scratch.local();
        int tx = tile % tilesX, ty = tile / tilesX;
        for (int py = std::max(ry0, ty * kTile); py < std::min(ry1, (ty + 1) * kTile); ++py) {
            for (int px = std::max(rx0, tx * kTile); px < std::min(rx1, (tx + 1) * kTile); ++px) {
                double x0 = (px + 0.5) / fb.width - 0.5;
                double y0 = 0.5 - (py + 0.5) / fb.height;
                exact::Ray ray{cam.position, (cam.direction + x0 * cam.right + y0 * cam.up).normalized()};
                ++c.camera;
                Rgb colour = tracer.trace(ray, 1.0, 0, exact::InteriorStack{}, false, c, s);
                float* out = &fb.rgb[(static_cast<std::size_t>(py) * fb.width + px) * 3];
                for (int k = 0; k < 3; ++k) {
                    if (std::isfinite(colour[k])) {
                        out[k] = static_cast<float>(colour[k]);
                    } else {
                        out[k] = 0.0f;
                        ++nonFinite;
                    }
                }
            }
        }
        progress.step();
    });
    auto t2 = Clock::now();

    // How the working values map to linear light for the image file (POV-Ray's gamma modes).
    const Settings& st = scene.settings;
    double effective = st.versionSet ? st.languageVersion : 3.62;
    fb.noGamma = !st.assumedGamma && effective < 3.7;
    double gamma = st.assumedGamma.value_or(1.0);
    if (!fb.noGamma && std::abs(gamma - 1.0) > 1e-12)
        for (float& v : fb.rgb) v = v > 0 ? static_cast<float>(std::pow(static_cast<double>(v), gamma)) : v;

    if (stats) {
        stats->features = analyseScene(scene);
        for (const auto& c : counters) {
            stats->cameraRays += c.camera;
            stats->reflectionRays += c.reflection;
            stats->refractionRays += c.refraction;
            stats->shadowRays += c.shadow;
            stats->intersectionTests += c.tests;
        }
        stats->nonFinitePixels = nonFinite;
        stats->setupSeconds = std::chrono::duration<double>(t1 - t0).count();
        stats->traceSeconds = std::chrono::duration<double>(t2 - t1).count();
    }
    return fb;
}

} // namespace pencil
