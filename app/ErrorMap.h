#pragma once
// `--error-map FILE.png`: a picture of pencil mode's predicted error and of its pencils. Each
// pixel's predicted error, in steps of the 8-bit output relative to the tolerance, runs from
// black (exact) through blue and green to yellow at the tolerance; pixels traced exactly are
// dark red; the borders of the camera pencils (after splitting) are drawn in grey.
#include "pencil/compare/Image.h"
#include "pencil/tracer/Render.h"

#include <string>

namespace pencil::app {

// `image` holds the render as written (linear light) with its error bounds.
void writeErrorMap(const std::string& path, const LinearImage& image, const std::vector<std::uint32_t>& pencils,
                   double tolerance);

} // namespace pencil::app
