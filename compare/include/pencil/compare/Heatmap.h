#pragma once
// A picture of where two images disagree: per pixel, the worst channel's |diff| / allowance.
// Black where identical, dark green to yellow as the difference grows to the allowance, red
// beyond it (brighter the further beyond, on a log scale up to 100 times the allowance).
#include "pencil/compare/Image.h"
#include "pencil/compare/ImageComparison.h"

namespace pencil {

// The colours are display colours; the image holds them decoded to linear, ready for
// writePng(path, heatmap, 8, false).
LinearImage differenceHeatmap(const LinearImage& ours, const LinearImage& ref, const ComparisonOptions& options);

} // namespace pencil
