// pencil render SCENE -o OUT [-W W] [-H H] [--mode pencil|exact] [--tolerance T] [--error-map FILE.png]
//                     [--threads N] [-I DIR] [-D NAME=VALUE] [--bits 8|16] [--linear] [--stats]
//                     [--stats-json FILE] [--quiet]
// and POV-Ray's spellings: +W640 +H480 +Oout.png +Iscene.pov +Lpath +WTn Declare=N=V
#include "CommandLine.h"
#include "ErrorMap.h"

#include "pencil/compare/AtomicFile.h"
#include "pencil/compare/ColourEncoding.h"
#include "pencil/compare/ImageIO.h"
#include "pencil/parser/Parser.h"
#include "pencil/tracer/Render.h"

#include <algorithm>
#include <array>
#include <sstream>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <tbb/global_control.h>
#include <unistd.h>

namespace pencil::app {

namespace {

int size(const std::string& s, const std::string& what) { return parseSize(s, what, 100000); }

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// How a frame is written and reported.
struct FrameOutput {
    std::string ext, statsJson, errorMap;
    int bits = 8;
    bool linear = false, quiet = false, printStats = false, pencil = true;
};

void writeStatsJson(const std::string& path, const RenderStats& s, double parseSeconds, double writeSeconds, int w,
                    int h) {
    std::ostringstream out; // written whole, atomically: never a partial file
    const SceneFeatures& f = s.features;
    out << "{\"features\": {\"objects\": " << f.objects << ", \"surfaces\": " << f.surfaces
        << ", \"csg\": " << f.csgObjects << ", \"transparent\": " << f.transparentSurfaces
        << ", \"refracting\": " << f.refractingSurfaces << ", \"reflective\": " << f.reflectiveSurfaces
        << ", \"checker\": " << f.checkerSurfaces << ", \"lights\": {\"point\": " << f.pointLights
        << ", \"spotlight\": " << f.spotLights << ", \"parallel\": " << f.parallelLights
        << ", \"shadowless\": " << f.shadowlessLights << "}},\n";
    out << " \"rays\": {\"camera\": " << s.cameraRays << ", \"reflection\": " << s.reflectionRays
        << ", \"refraction\": " << s.refractionRays << ", \"shadow\": " << s.shadowRays << "},\n"
        << " \"intersection_tests\": " << s.intersectionTests << ",\n"
        << " \"searches\": {\"scene\": " << s.sceneSearches << ", \"list\": " << s.listSearches << "},\n"
        << " \"mode\": \"" << s.mode << "\", \"tolerance\": " << s.tolerance << ",\n"
        << " \"pencil\": {\"pencils\": " << s.pencil.pencils << ", \"splits\": " << s.pencil.splits
        << ", \"exact_rays\": " << s.pencil.exactRays << ", \"surface_hits\": " << s.pencil.surfaceHits
        << ", \"paraxial_hits\": " << s.pencil.paraxialHits << ", \"paraxial_fallbacks\": " << s.pencil.paraxialFallbacks

        << ", \"model_lit_rays\": " << s.pencil.modelLitRays
        << ", \"model_coloured_rays\": " << s.pencil.modelColouredRays
        << ", \"background_rays\": " << s.pencil.backgroundRays
        << ", \"shadow_volumes_clear\": " << s.pencil.shadowVolumesClear
        << ", \"shadow_volumes_blocked\": " << s.pencil.shadowVolumesBlocked
        << ", \"shadow_volumes_crossed\": " << s.pencil.shadowVolumesCrossed
        << ", \"lights_culled\": " << s.pencil.lightsCulled
        << ", \"matrices\": {\"transfer\": " << s.pencil.transferMatrices << ", \"surface\": " << s.pencil.surfaceMatrices
        << "}, \"retraced_pixels\": " << s.pencil.retracedPixels << "},\n"
        << " \"non_finite_pixels\": " << s.nonFinitePixels << ",\n"
        << " \"width\": " << w << ", \"height\": " << h << ",\n"
        << " \"seconds\": {\"parse\": " << parseSeconds << ", \"setup\": " << s.setupSeconds
        << ", \"trace\": " << s.traceSeconds << ", \"write\": " << writeSeconds << "}}\n";
    try {
        writeTextFileAtomically(path, out.str());
    } catch (const std::exception& e) {
        throw UsageError{"cannot write the statistics file '" + path + "': " + e.what()};
    }
}

} // namespace

int renderFrame(const std::string& scenePath, const std::string& output, ParseOptions parse, RenderOptions render,
                const FrameOutput& out);

// One bound of a region: a 1-based pixel number, or a fraction of the size ("0.5").
int regionBound(const std::string& v, int size, bool end) {
    if (v.empty()) return end ? size : 0;
    char* e = nullptr;
    double d = std::strtod(v.c_str(), &e);
    if (*e || !std::isfinite(d) || d < 0) throw UsageError{"bad region bound '" + v + "'"};
    const bool fraction = v.find('.') != std::string::npos && d <= 1.0;
    // Clamped before the conversion to int (a bound past INT_MAX has no int value).
    const double pixel = fraction ? (end ? std::round(d * size) : std::floor(d * size))
                                  : std::floor(d) - (end ? 0 : 1); // 1-based inclusive -> [begin, end)
    return static_cast<int>(std::clamp(pixel, 0.0, static_cast<double>(size)));
}

int renderCommand(std::vector<std::string> args) {
    ParseOptions parse;
    takeParseOptions(args, parse);
    RenderOptions render;
    std::string output, scenePath;
    FrameOutput out;
    int width = 0, height = 0;
    if (auto v = takeValue(args, "-o")) output = *v;
    if (auto v = takeValue(args, "-W")) width = size(*v, "-W");
    if (auto v = takeValue(args, "-H")) height = size(*v, "-H");
    if (auto v = takeValue(args, "--threads")) render.threads = size(*v, "--threads");
    if (auto v = takeValue(args, "--bits")) out.bits = size(*v, "--bits");
    if (auto v = takeValue(args, "--stats-json")) out.statsJson = *v;
    if (auto v = takeValue(args, "--mode")) {
        if (*v != "exact" && *v != "pencil") throw UsageError{"unknown --mode '" + *v + "' (available: pencil, exact)"};
        out.pencil = *v == "pencil";
    }
    if (auto v = takeValue(args, "--tolerance")) {
        char* end = nullptr;
        double t = std::strtod(v->c_str(), &end);
        if (v->empty() || *end || !std::isfinite(t) || t < 0 || t > 255)
            throw UsageError{"--tolerance needs a number of 8-bit steps from 0 to 255, got '" + *v + "'"};
        render.tolerance = t;
    }
    if (auto v = takeValue(args, "--error-map")) {
        out.errorMap = *v;
        if (lower(std::filesystem::path(*v).extension().string()) != ".png")
            throw UsageError{"--error-map writes a PNG: give a .png name, got '" + *v + "'"};
    }
    out.linear = takeFlag(args, "--linear");
    out.printStats = takeFlag(args, "--stats");
    out.quiet = takeFlag(args, "--quiet");
    // A part of the image, as POV-Ray's +SC/+SR/+EC/+ER (first/last column/row, 1-based and
    // inclusive, or fractions of the size when written with a point and at most 1), or
    // --region X0,Y0,X1,Y1 in the same terms.
    std::string region[4];
    if (auto v = takeValue(args, "--region")) {
        std::stringstream ss(*v);
        for (int i = 0; i < 4; ++i)
            if (!std::getline(ss, region[i], ',')) throw UsageError{"--region needs X0,Y0,X1,Y1, got '" + *v + "'"};
    }
    // Animation, as POV-Ray: +KFIn/+KFFn frames, +KIf/+KFf clock range, +SFn/+EFn a subset.
    int initialFrame = 1, finalFrame = 1, subsetStart = 0, subsetEnd = 0;
    double initialClock = 0.0, finalClock = 1.0;
    auto number = [](const std::string& v, const std::string& what) {
        char* end = nullptr;
        double d = std::strtod(v.c_str(), &end);
        if (v.empty() || *end || !std::isfinite(d)) throw UsageError{what + " needs a number, got '" + v + "'"};
        return d;
    };
    auto frame = [&](const std::string& v, const std::string& what) {
        double d = number(v, what);
        if (d < 0 || d > 1e7 || d != std::floor(d)) throw UsageError{what + " needs a frame number, got '" + v + "'"};
        return static_cast<int>(d);
    };
    for (const auto& a : args) {
        if (a.rfind("+KFI", 0) == 0 && a.size() > 4) initialFrame = frame(a.substr(4), "+KFI");
        else if (a.rfind("+KFF", 0) == 0 && a.size() > 4) finalFrame = frame(a.substr(4), "+KFF");
        else if (a.rfind("+KI", 0) == 0 && a.size() > 3) initialClock = number(a.substr(3), "+KI");
        else if (a.rfind("+KF", 0) == 0 && a.size() > 3) finalClock = number(a.substr(3), "+KF");
        else if (a.rfind("+SF", 0) == 0 && a.size() > 3) subsetStart = frame(a.substr(3), "+SF");
        else if (a.rfind("+EF", 0) == 0 && a.size() > 3) subsetEnd = frame(a.substr(3), "+EF");
        else if (a.rfind("+SC", 0) == 0 && a.size() > 3) region[0] = a.substr(3);
        else if (a.rfind("+SR", 0) == 0 && a.size() > 3) region[1] = a.substr(3);
        else if (a.rfind("+EC", 0) == 0 && a.size() > 3) region[2] = a.substr(3);
        else if (a.rfind("+ER", 0) == 0 && a.size() > 3) region[3] = a.substr(3);
        else if (a.rfind("+O", 0) == 0 && a.size() > 2) output = a.substr(2);
        else if (a.rfind("+I", 0) == 0 && a.size() > 2) scenePath = a.substr(2);
        else if (a.rfind("+W", 0) == 0 && a.size() > 2 && a[2] != 'T') width = size(a.substr(2), "+W");
        else if (a.rfind("+WT", 0) == 0 && a.size() > 3) render.threads = size(a.substr(3), "+WT");
        else if (a.rfind("+H", 0) == 0 && a.size() > 2) height = size(a.substr(2), "+H");
        else if (!a.empty() && a[0] != '-' && a[0] != '+' && scenePath.empty()) scenePath = a;
        else throw UsageError{"unexpected argument '" + a + "'"};
    }
    if (scenePath.empty() || output.empty())
        throw UsageError{"usage: pencil render SCENE -o OUT.png|OUT.exr [-W W] [-H H] [--mode pencil|exact] "
                         "[--tolerance T] [--error-map FILE.png] [--threads N] [-I DIR] [-D NAME=VALUE] [--bits 8|16] "
                         "[--linear] [--stats] [--stats-json FILE] [--quiet]"};
    if (out.bits != 8 && out.bits != 16) throw UsageError{"--bits must be 8 or 16"};
    std::string ext = lower(std::filesystem::path(output).extension().string());
    out.ext = ext;
    if (ext != ".png" && ext != ".exr")
        throw UsageError{"cannot tell the image format of '" + output + "': use a .png or .exr name"};
    // The outputs' folders, and outputs over inputs, are checked per frame (checkOutputs).

    if (finalFrame < initialFrame) throw UsageError{"+KFF must not be smaller than +KFI"};
    const bool animated = finalFrame > initialFrame;
    int first = std::max(initialFrame, subsetStart ? subsetStart : initialFrame);
    int last = std::min(finalFrame, subsetEnd ? subsetEnd : finalFrame);
    if (animated && first > last) throw UsageError{"the frame subset +SF/+EF lies outside +KFI..+KFF"};
    const std::string baseOutput = output;

    // The size (image_width / image_height must be known while parsing) and the region are the
    // same for every frame.
    auto [headerWidth, headerHeight] = sceneHeaderSize(scenePath);
    render.width = width ? width : headerWidth;
    render.height = height ? height : headerHeight;
    // Colour and error planes in float, plus the 8/16-bit copy the writer makes.
    double bytes = static_cast<double>(render.width) * render.height * 3 * (2 * sizeof(float) + 2);
    double physical = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
    if (physical > 0 && bytes > 0.75 * physical)
        throw UsageError{"an image of " + std::to_string(render.width) + "x" + std::to_string(render.height) + " needs " +
                         std::to_string(static_cast<long long>(bytes / (1 << 20))) + " MiB of memory, more than this " +
                         "machine can give (" + std::to_string(static_cast<long long>(physical / (1 << 20))) + " MiB)"};
    parse.imageWidth = render.width;
    parse.imageHeight = render.height;
    render.x0 = regionBound(region[0], render.width, false);
    render.y0 = regionBound(region[1], render.height, false);
    render.x1 = regionBound(region[2], render.width, true);
    render.y1 = regionBound(region[3], render.height, true);
    if (render.x0 >= render.x1 || render.y0 >= render.y1) throw UsageError{"the region is empty"};
    // --threads bounds the whole of each frame: its render and the writing of its files.
    std::unique_ptr<tbb::global_control> limit;
    if (render.threads > 0)
        limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      render.threads);
    for (int frameNo = animated ? first : 0; frameNo <= (animated ? last : 0); ++frameNo) {
        if (animated) {
            // clock runs from +KI at the first frame to +KF at the last; names get the frame
            // number padded to the digits of the last frame (anim.png -> anim001.png).
            double delta = (finalClock - initialClock) / (finalFrame - initialFrame);
            parse.clock = initialClock + delta * (frameNo - initialFrame);
            parse.clockOn = true;
            parse.clockDelta = delta;
            parse.initialClock = initialClock;
            parse.finalClock = finalClock;
            parse.frameNumber = frameNo;
            parse.initialFrame = initialFrame;
            parse.finalFrame = finalFrame;
            std::filesystem::path b(baseOutput);
            std::string digits = std::to_string(finalFrame), n = std::to_string(frameNo);
            n = std::string(digits.size() > n.size() ? digits.size() - n.size() : 0, '0') + n;
            output = (b.parent_path() / (b.stem().string() + n + b.extension().string())).string();
        }
        // Every output checked before the frame is rendered, so that a bad one leaves no file.
        checkOutputs({{scenePath, "the scene"}},
                     {{output, "the image"}, {out.errorMap, "--error-map"}, {out.statsJson, "--stats-json"}});
        int rc = renderFrame(scenePath, output, parse, render, out);
        if (rc != 0) return rc;
    }
    return 0;
}

int renderFrame(const std::string& scenePath, const std::string& output, ParseOptions parse, RenderOptions render,
                const FrameOutput& out) {
    const bool quiet = out.quiet, linear = out.linear;
    using Clock = std::chrono::steady_clock;
    auto t0 = Clock::now();
    std::ostringstream sink;
    if (quiet) parse.messages = &sink;
    Scene scene = parseScene(scenePath, parse);
    auto t1 = Clock::now();

    render.progress = !quiet;
    RenderStats stats;
    Framebuffer fb = out.pencil ? renderPencil(scene, render, &stats) : renderExact(scene, render, &stats);

    auto t2 = Clock::now();
    LinearImage image;
    image.width = fb.width;
    image.height = fb.height;
    image.rgb = std::move(fb.rgb);
    image.error = std::move(fb.error);
    if (fb.noGamma && !linear) {
        // Legacy scenes without assumed_gamma: POV-Ray writes the values unencoded; undo the
        // writer's sRGB step so that the file holds them as computed. An error bound e around
        // v becomes the larger side of the decoded interval.
        for (std::size_t i = 0; i < image.rgb.size(); ++i) {
            float v = std::clamp(image.rgb[i], 0.0f, 1.0f), e = image.error[i];
            float at = srgbDecode(v);
            if (e > 0)
                image.error[i] = std::nextafter(std::max(srgbDecode(std::min(v + e, 1.0f)) - at,
                                                         at - srgbDecode(std::max(v - e, 0.0f))),
                                                1.0f);
            image.rgb[i] = at;
        }
    }
    if (!out.errorMap.empty()) writeErrorMap(out.errorMap, image, fb.pencils, render.tolerance);
    if (out.ext == ".exr") {
        writeExr(output, image);
    } else {
        image.error.clear();
        writePng(output, image, out.bits, linear);
    }
    auto t3 = Clock::now();
    double parseS = std::chrono::duration<double>(t1 - t0).count(), writeS = std::chrono::duration<double>(t3 - t2).count();
    if (stats.nonFinitePixels && !quiet)
        std::cerr << "pencil render: " << stats.nonFinitePixels << " channel values were NaN or infinite (written as 0)\n";
    if (out.printStats) {
        const SceneFeatures& f = stats.features;
        std::fprintf(stderr,
                     "scene       %llu objects (%llu surfaces, %llu CSG): %llu transparent, %llu refracting, "
                     "%llu reflective, %llu checker; lights %llu point, %llu spot, %llu parallel (%llu shadowless)\n",
                     static_cast<unsigned long long>(f.objects), static_cast<unsigned long long>(f.surfaces),
                     static_cast<unsigned long long>(f.csgObjects), static_cast<unsigned long long>(f.transparentSurfaces),
                     static_cast<unsigned long long>(f.refractingSurfaces),
                     static_cast<unsigned long long>(f.reflectiveSurfaces), static_cast<unsigned long long>(f.checkerSurfaces),
                     static_cast<unsigned long long>(f.pointLights), static_cast<unsigned long long>(f.spotLights),
                     static_cast<unsigned long long>(f.parallelLights), static_cast<unsigned long long>(f.shadowlessLights));
        std::fprintf(stderr,
                     "rays        camera %llu  reflection %llu  refraction %llu  shadow %llu\n"
                     "tests       %llu intersection tests\n"
                     "time        parse %.3f s  setup %.3f s  trace %.3f s  write %.3f s\n",
                     static_cast<unsigned long long>(stats.cameraRays), static_cast<unsigned long long>(stats.reflectionRays),
                     static_cast<unsigned long long>(stats.refractionRays), static_cast<unsigned long long>(stats.shadowRays),
                     static_cast<unsigned long long>(stats.intersectionTests), parseS, stats.setupSeconds,
                     stats.traceSeconds, writeS);
        double pixels = static_cast<double>(fb.width) * fb.height;
        std::fprintf(stderr, "searches    %.3f per pixel through the scene, %.3f per pixel through given objects\n",
                     stats.sceneSearches / pixels, stats.listSearches / pixels);
        if (stats.mode == "pencil") {
            const PencilStats& p = stats.pencil;
            std::fprintf(stderr,
                         "pencils     %llu proven, %llu splits; tolerance %g steps\n"
                         "hits        %llu from matrices sharing their sub-pencil's shading (%llu over the tolerance, "
                         "then exact), %llu exact on a proven "
                         "surface, %llu rays to the background, %llu rays traced exactly, %llu pixels retraced\n"
                         "lighting    %llu rays lit from a first-order model of their patch's light (%llu of them on flat "
                         "patches whose reflections provably meet nothing, sending no ray on)\n"
                         "matrices    %llu transfer, %llu surface\n"
                         "shadows     %llu volumes clear, %llu with occluders, %llu crossing only glass (the ball or lens shaded, or a ball in the way); %llu lights culled "
                         "(outside a spot cone, behind every point or in an opaque ball's umbra)\n",
                         static_cast<unsigned long long>(p.pencils), static_cast<unsigned long long>(p.splits),
                         stats.tolerance, static_cast<unsigned long long>(p.paraxialHits),
                         static_cast<unsigned long long>(p.paraxialFallbacks), static_cast<unsigned long long>(p.surfaceHits),
                         static_cast<unsigned long long>(p.backgroundRays), static_cast<unsigned long long>(p.exactRays),
                         static_cast<unsigned long long>(p.retracedPixels), static_cast<unsigned long long>(p.modelLitRays),
                         static_cast<unsigned long long>(p.modelColouredRays),
                         static_cast<unsigned long long>(p.transferMatrices),
                         static_cast<unsigned long long>(p.surfaceMatrices),
                         static_cast<unsigned long long>(p.shadowVolumesClear),
                         static_cast<unsigned long long>(p.shadowVolumesBlocked),
                         static_cast<unsigned long long>(p.shadowVolumesCrossed),
                         static_cast<unsigned long long>(p.lightsCulled));
        }
    }
    if (!out.statsJson.empty()) {
        try {
            writeStatsJson(out.statsJson, stats, parseS, writeS, fb.width, fb.height);
        } catch (...) { // no frame left half reported: its image and error map go too
            std::error_code ec;
            std::filesystem::remove(output, ec);
            if (!out.errorMap.empty()) std::filesystem::remove(out.errorMap, ec);
            throw;
        }
    }
    return 0;
}

} // namespace pencil::app
