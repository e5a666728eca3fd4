#include "ErrorMap.h"

#include "pencil/compare/ColourEncoding.h"
#include "pencil/compare/ImageIO.h"

#include <algorithm>
#include <cmath>

namespace pencil::app {

void writeErrorMap(const std::string& path, const LinearImage& image, const std::vector<std::uint32_t>& pencils,
                   double tolerance) {
    LinearImage map;
    map.width = image.width;
    map.height = image.height;
    map.rgb.assign(image.rgb.size(), 0.0f);
    const double scale = tolerance > 0 ? tolerance : 0.5;
    auto put = [&](std::size_t p, double r, double g, double b) {
        // Display colours, decoded so that the sRGB writer gives them back.
        map.rgb[3 * p] = srgbDecode(static_cast<float>(r));
        map.rgb[3 * p + 1] = srgbDecode(static_cast<float>(g));
        map.rgb[3 * p + 2] = srgbDecode(static_cast<float>(b));
    };
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            std::size_t p = static_cast<std::size_t>(y) * image.width + x;
            std::uint32_t id = pencils.empty() ? 0 : pencils[p];
            bool border = id != 0 && ((x + 1 < image.width && pencils[p + 1] != id) ||
                                      (y + 1 < image.height && pencils[p + image.width] != id));
            double steps = 0;
            for (int k = 0; k < 3; ++k) {
                float v = image.rgb[3 * p + k], e = image.error.empty() ? 0.0f : image.error[3 * p + k];
                float lo = std::clamp(v - e, 0.0f, 1.0f), hi = std::clamp(v + e, 0.0f, 1.0f);
                steps = std::max(steps, 255.0 * std::max<double>(srgbEncode(hi) - srgbEncode(lo), hi - lo) / 2);
            }
            double t = std::clamp(steps / scale, 0.0, 1.0);
            if (border) put(p, 0.45, 0.45, 0.45);
            else if (id == 0) put(p, 0.35, 0.05, 0.05);
            else if (t == 0) put(p, 0.0, 0.0, 0.0);
            else if (t < 0.5) put(p, 0.0, 0.3 + 0.9 * t, 1.0 - 1.6 * t); // blue to green
            else put(p, 2.0 * (t - 0.5), 0.75 + 0.25 * (t - 0.5) * 2, 0.2 * (1 - t)); // green to yellow
        }
    writePng(path, map, 8, false);
}

} // namespace pencil::app
