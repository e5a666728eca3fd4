#pragma once
// Transfer functions of image files, as POV-Ray 3.7 writes them (float precision matters for
// pixel-exact agreement: POV-Ray encodes in float).

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace pencil {

// sRGB encoding of a linear value in [0,1]: 12.92x below 0.0031308, else 1.055 x^(1/2.4) - 0.055.
float srgbEncode(float linear);
float srgbDecode(float encoded);
// POV-Ray's quantisation: floor(clip(v, 0, 1) * max + 0.5) (inline: it runs per sample).
inline unsigned quantise(float v, unsigned maxValue) {
    const float c = std::clamp(v, 0.0f, 1.0f);
    // floor of a value >= 0.5 is its truncation (a conversion, where std::floor was a call).
    return static_cast<unsigned>(c * static_cast<float>(maxValue) + 0.5f);
}

// quantise(srgbEncode(v), maxValue) for maxValue 255 or 65535, the same for every float, at a
// fraction of the cost (the power per sample was most of a PNG's writing time). The composite
// never decreases with v (checked over every float in [0, 1] at both depths), so its value is
// the number of levels whose least input is at or below v: found in a table of those least
// inputs, built once per depth from the encoding itself. The table (256 KiB at 16 bits) is
// entered near the answer: buckets of 2^13 consecutive float bit patterns (a 1/1024 octave, in
// which a float is linear in its bit pattern and the encoding nearly so) give the levels at
// their ends, and the level at v is interpolated between them, within a level or two of the
// answer; one step each way (branch-free), then steps until the table agrees, make it exact.
// A binary search within the bucket instead (up to 5 steps, each a mispredicted branch) was
// two thirds of a 1280x960 16-bit PNG's writing time (perf). NaN gives 0.
class SrgbQuantiser {
public:
    static const SrgbQuantiser& forMax(unsigned maxValue);
    unsigned operator()(float v) const {
        if (!(v > 0.0f)) return 0;
        if (v >= 1.0f) return maxValue_;
        std::uint32_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        if (bits < lowBits_) return 0; // below the power of two under least_[1]
        const std::uint32_t offset = bits - lowBits_;
        const std::size_t b = offset >> kBucketShift;
        const unsigned lo = first_[b], span = first_[b + 1] - lo; // least_[lo] <= v < least_[lo + span + 1]
        const float* least = least_.data();
        unsigned q = lo + ((span * (offset & kBucketMask)) >> kBucketShift);
        q += least[q + 1] <= v ? 1u : 0u; // least_ ends in +inf: q + 1 is always a valid index
        q -= least[q] > v ? 1u : 0u;
        while (least[q + 1] <= v) ++q;
        while (least[q] > v) --q;
        return q;
    }

private:
    static constexpr unsigned kBucketShift = 13;
    static constexpr std::uint32_t kBucketMask = (1u << kBucketShift) - 1;
    explicit SrgbQuantiser(unsigned maxValue);
    unsigned maxValue_;
    std::vector<float> least_; // least_[k]: the least float with quantise(srgbEncode(.)) >= k; then +inf
    std::uint32_t lowBits_ = 0;          // bit pattern of the largest power of two <= least_[1]
    std::vector<std::uint16_t> first_;   // first_[b]: the level at bucket b's least float; then maxValue
};

} // namespace pencil
