#include "pencil/compare/ColourEncoding.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace pencil {

float srgbEncode(float x) {
    if (x <= 0.0031308f) return 12.92f * x;
    return 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float srgbDecode(float v) {
    if (v <= 0.04045f) return v / 12.92f;
    return std::pow((v + 0.055f) / 1.055f, 2.4f);
}


SrgbQuantiser::SrgbQuantiser(unsigned maxValue) : maxValue_(maxValue), least_(maxValue + 2, 0.0f) {
    auto level = [&](float v) { return quantise(srgbEncode(v), maxValue); };
    // Each level on its own (the composite never decreases, so the least float reaching k does
    // not depend on k - 1's), in parallel: the 16-bit table takes 8 ms on one thread, built at
    // the first 16-bit sRGB write (a 1280x960 PNG's writing went from 57 to 55 ms, medians of 8).
    // (Isolated: a thread waiting here takes none of its caller's other tasks, which could come
    // back to this table while it is being built.)
    using Levels = tbb::blocked_range<unsigned>;
    tbb::this_task_arena::isolate([&] {
        tbb::parallel_for(Levels(1, maxValue + 1), [&](const Levels& r) {
            for (unsigned k = r.begin(); k < r.end(); ++k) {
                // The exact inverse of the encoding at the level's lower edge, then ulp steps to the
                // float where the level is first reached (a few at most: both are rounded once).
                double edge = (static_cast<double>(k) - 0.5) / maxValue;
                double guess = edge <= 0.04045 ? edge / 12.92 : std::pow((edge + 0.055) / 1.055, 2.4);
                float v = static_cast<float>(guess);
                while (level(v) < k) v = std::nextafter(v, 2.0f);
                while (level(std::nextafter(v, -1.0f)) >= k) v = std::nextafter(v, -1.0f);
                least_[k] = v;
            }
        });
    });
    least_[maxValue + 1] = INFINITY; // the interpolated level's step up never reads past the table
    // The buckets, from the power of two at or below least_[1] (every float under it gives 0) up
    // to 1.0 (a power of two too, so the range is a whole number of buckets).
    std::uint32_t one;
    const float oneF = 1.0f;
    std::memcpy(&one, &oneF, sizeof one);
    std::memcpy(&lowBits_, &least_[1], sizeof lowBits_);
    lowBits_ &= 0xff800000u; // the exponent alone: the power of two
    const std::size_t buckets = (one - lowBits_) >> kBucketShift;
    first_.resize(buckets + 1);
    for (std::size_t b = 0; b < buckets; ++b) {
        const std::uint32_t bits = lowBits_ + static_cast<std::uint32_t>(b << kBucketShift);
        float v;
        std::memcpy(&v, &bits, sizeof v);
        const auto above = std::upper_bound(least_.begin(), least_.end() - 1, v); // the sentinel left out
        first_[b] = static_cast<std::uint16_t>(above - least_.begin() - 1);
    }
    first_[buckets] = static_cast<std::uint16_t>(maxValue);
}

const SrgbQuantiser& SrgbQuantiser::forMax(unsigned maxValue) {
    // Built on first use (thread-safe statics); the 16-bit table takes a few milliseconds.
    if (maxValue == 255) {
        static const SrgbQuantiser eight(255);
        return eight;
    }
    if (maxValue == 65535) {
        static const SrgbQuantiser sixteen(65535);
        return sixteen;
    }
    throw std::invalid_argument("SrgbQuantiser: 255 or 65535 levels only");
}

} // namespace pencil
