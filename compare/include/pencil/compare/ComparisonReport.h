#pragma once
// The comparison, written for people (a short table) and for tools (JSON).
#include "pencil/compare/ImageComparison.h"

#include <string>

namespace pencil {

struct ComparisonNames {
    std::string ours, ref;        // file names as given
    std::string refEncoding;      // e.g. "8-bit sRGB", for the floor's description
};

// Pixels, max and mean difference, PSNR, share within the allowance, then the worst pixels.
std::string comparisonTable(const ComparisonResult& result, const ComparisonOptions& options, const ComparisonNames& names);

// The same as a JSON object: {"ours", "reference", "width", "height", "pixels", "max_diff",
// "mean_diff", "psnr" (null when identical), "identical", "share_within", "pixels_within",
// "passed", "allowance": {...}, "worst": [{"x", "y", "ours", "ref", "allowance", "excess"}]}.
std::string comparisonJson(const ComparisonResult& result, const ComparisonOptions& options, const ComparisonNames& names);

// "8-bit sRGB", "16-bit linear", "half float", "float": how an image was stored.
std::string encodingName(const LinearImage& image);

} // namespace pencil
