#pragma once
// Pixel-by-pixel comparison of our image against POV-Ray's, in linear light. A channel passes
// when |ours - ref| <= allowed + floor: `allowed` is the error bound our renderer predicted for
// it (the image's error channels) or else a fixed tolerance, and `floor` is what the reference's
// own quantisation can hide (4 quanta of its encoding at its value), unless a floor is given.
#include "pencil/compare/Image.h"

#include <array>
#include <optional>
#include <vector>

namespace pencil {

struct ComparisonOptions {
    double tolerance = 0.0;      // linear; used for images without error channels
    std::optional<double> floor; // linear; default: 4 quanta of the reference's encoding
    int worstCount = 10;         // how many of the worst pixels to keep
};

struct PixelDifference {
    int x = 0, y = 0;
    std::array<float, 3> ours{}, ref{};
    std::array<double, 3> allowance{}; // allowed + floor per channel
    double excess = 0.0;               // max over channels of |ours - ref| - allowance (> 0 fails)
};

struct ComparisonResult {
    int width = 0, height = 0;
    long pixels = 0;
    long pixelsWithin = 0;    // pixels whose three channels all pass
    double maxDiff = 0.0;     // max |ours - ref| over all channels
    double meanDiff = 0.0;    // mean |ours - ref| over all channels
    double psnr = 0.0;        // dB, peak 1.0, over all channels; +inf when identical
    bool usedErrorChannels = false;
    double p999Diff = 0.0;    // 99.9th percentile over pixels of the largest channel |ours - ref|
    // How the differences compare with the predicted bounds (error channels): over the channels
    // whose bound exceeds the floor, |ours - ref| / bound at the median, the 99th percentile and the
    // maximum (a real prediction sits below 1 with little to spare; a padded one far below).
    long boundedChannels = 0;
    double boundRatioMedian = 0.0, boundRatioP99 = 0.0, boundRatioMax = 0.0;
    std::vector<PixelDifference> worst; // by excess, largest first (ties: row-major order); pixels
                                        // equal to the reference are not listed

    double shareWithin() const { return pixels ? double(pixelsWithin) / double(pixels) : 1.0; }
    bool passed() const { return pixelsWithin == pixels; }
};

// The floor for a reference channel value `ref` (linear) of an image with the given encoding:
// `quanta` code steps of that encoding, converted to linear at that value (the larger of the
// steps up and down, clamped to [0, 1]). Float encodings (EXR, bits 16 = half, 32 = float) use
// `quanta` units in the last place.
double quantisationFloor(float ref, int bits, bool srgb, bool floatingPoint = false, int quanta = 4);

// Compares `ours` against `ref`. Throws ImageError on a size mismatch or inconsistent images.
ComparisonResult compareImages(const LinearImage& ours, const LinearImage& ref, const ComparisonOptions& options);

// The allowance (allowed + floor) of one channel, as compareImages uses it; `i` indexes rgb.
double channelAllowance(const LinearImage& ours, const LinearImage& ref, std::size_t i, const ComparisonOptions& options);

} // namespace pencil
