#include "pencil/compare/ImageComparison.h"

#include "pencil/compare/ColourEncoding.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pencil {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A code value's linear value: sRGB as the reader decodes it (in float), linear data exactly.
double decodeCode(unsigned q, unsigned maxValue, bool srgb) {
    if (srgb) return srgbDecode(static_cast<float>(q) / static_cast<float>(maxValue));
    return double(q) / double(maxValue);
}

// Units in the last place of a binary float format with `mantissa` stored bits and the given
// smallest normal exponent, at |v|.
double floatUlp(double v, int mantissa, int minExponent) {
    v = std::abs(v);
    if (!std::isfinite(v)) return 0.0;
    int e = minExponent; // zero and subnormals: the spacing of the smallest normals
    if (v >= std::ldexp(1.0, minExponent)) {
        std::frexp(v, &e); // v = m * 2^e, m in [0.5, 1): the leading bit is 2^(e-1)
        e -= 1;
    }
    return std::ldexp(1.0, e - mantissa);
}

void checkConsistent(const LinearImage& image, const char* which) {
    std::size_t n = std::size_t(3) * std::max(image.width, 0) * std::max(image.height, 0);
    if (image.rgb.size() != n || (!image.error.empty() && image.error.size() != n))
        throw ImageError(std::string("the ") + which + " image's pixel data does not match its size");
}

} // namespace

double quantisationFloor(float ref, int bits, bool srgb, bool floatingPoint, int quanta) {
    if (std::isnan(ref)) return 0.0; // the channel fails anyway; no code value to step from
    if (floatingPoint) return quanta * (bits == 16 ? floatUlp(ref, 10, -14) : floatUlp(ref, 23, -126));
    unsigned maxValue = (1u << std::clamp(bits, 1, 16)) - 1;
    unsigned q = quantise(srgb ? srgbEncode(ref) : ref, maxValue);
    unsigned step = static_cast<unsigned>(std::max(quanta, 0));
    unsigned up = std::min(q + step, maxValue), down = q >= step ? q - step : 0u;
    double at = decodeCode(q, maxValue, srgb);
    return std::max(std::abs(decodeCode(up, maxValue, srgb) - at), std::abs(at - decodeCode(down, maxValue, srgb)));
}

double channelAllowance(const LinearImage& ours, const LinearImage& ref, std::size_t i, const ComparisonOptions& o) {
    double allowed = o.tolerance;
    if (!ours.error.empty()) {
        // A negative bound is no bound; a NaN one stays NaN, so the channel fails visibly.
        double e = ours.error[i];
        allowed = e < 0.0 ? 0.0 : e;
    }
    double floor = o.floor ? *o.floor : quantisationFloor(ref.rgb[i], ref.bits, ref.srgb, ref.floatingPoint);
    return allowed + floor;
}

ComparisonResult compareImages(const LinearImage& ours, const LinearImage& ref, const ComparisonOptions& o) {
    if (ours.width != ref.width || ours.height != ref.height)
        throw ImageError("size mismatch: ours is " + std::to_string(ours.width) + "x" + std::to_string(ours.height) +
                         ", the reference " + std::to_string(ref.width) + "x" + std::to_string(ref.height));
    checkConsistent(ours, "our");
    checkConsistent(ref, "reference");

    ComparisonResult r;
    r.width = ours.width;
    r.height = ours.height;
    r.pixels = long(ours.width) * ours.height;
    r.usedErrorChannels = !ours.error.empty();
    auto worse = [](const PixelDifference& a, const PixelDifference& b) {
        if (a.excess != b.excess) return a.excess > b.excess;
        return a.y != b.y ? a.y < b.y : a.x < b.x;
    };
    double sum = 0.0, sumSquares = 0.0;
    std::vector<double> pixelDiffs, ratios;
    pixelDiffs.reserve(static_cast<std::size_t>(r.pixels));
    std::size_t keep = static_cast<std::size_t>(std::max(o.worstCount, 0));
    for (int y = 0; y < ours.height; ++y) {
        for (int x = 0; x < ours.width; ++x) {
            std::size_t i = ours.index(x, y);
            PixelDifference p;
            p.x = x;
            p.y = y;
            p.excess = -kInf;
            bool within = true;
            double pixelDiff = 0.0;
            for (int c = 0; c < 3; ++c) {
                // An integer reference holds clipped values: compare ours clipped the same way
                // (clipping moves a value by no more than it moves the bound's interval).
                p.ours[c] = ref.floatingPoint ? ours.rgb[i + c] : std::clamp(ours.rgb[i + c], 0.0f, 1.0f);
                p.ref[c] = ref.rgb[i + c];
                double d = std::abs(double(p.ours[c]) - double(p.ref[c]));
                if (std::isnan(d)) d = kInf; // a NaN pixel is as wrong as it gets
                p.allowance[c] = channelAllowance(ours, ref, i + c, o);
                within = within && d <= p.allowance[c];
                double excess = d - p.allowance[c];
                p.excess = std::max(p.excess, std::isnan(excess) ? kInf : excess);
                r.maxDiff = std::max(r.maxDiff, d);
                pixelDiff = std::max(pixelDiff, d);
                // Only bounds above the floor say something about the prediction.
                if (!ours.error.empty() && ours.error[i + c] > p.allowance[c] - ours.error[i + c])
                    ratios.push_back(d / ours.error[i + c]);
                sum += d;
                sumSquares += d * d;
            }
            if (within) ++r.pixelsWithin;
            pixelDiffs.push_back(pixelDiff);
            // The worst few, kept sorted: only a pixel worse than the last kept one moves in. A
            // pixel equal to the reference says nothing, however small its allowance.
            bool differs = p.ours != p.ref || std::isinf(p.excess);
            if (keep && differs && (r.worst.size() < keep || worse(p, r.worst.back()))) {
                r.worst.insert(std::upper_bound(r.worst.begin(), r.worst.end(), p, worse), p);
                if (r.worst.size() > keep) r.worst.pop_back();
            }
        }
    }
    auto quantile = [](std::vector<double>& v, double q) {
        if (v.empty()) return 0.0;
        std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * double(v.size() - 1) + 0.5));
        std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
        return v[k];
    };
    r.p999Diff = quantile(pixelDiffs, 0.999);
    r.boundedChannels = static_cast<long>(ratios.size());
    r.boundRatioMedian = quantile(ratios, 0.5);
    r.boundRatioP99 = quantile(ratios, 0.99);
    r.boundRatioMax = quantile(ratios, 1.0);
    double samples = 3.0 * double(r.pixels);
    r.meanDiff = samples > 0 ? sum / samples : 0.0;
    double mse = samples > 0 ? sumSquares / samples : 0.0;
    r.psnr = mse == 0.0 ? kInf : 10.0 * std::log10(1.0 / mse);
    return r;
}

} // namespace pencil
