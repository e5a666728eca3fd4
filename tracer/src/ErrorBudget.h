#pragma once
// The tolerance of pencil mode, stated in steps of the 8-bit output (T = 0.5: invisible in an
// 8-bit PNG), turned into a test on a working-space value and its error bound. The output may
// be written sRGB-encoded or linear, so a bound passes only if it stays within T steps in both.
#include "pencil/parser/Scene.h"

#include <array>
#include <bit>
#include <cstdint>

namespace pencil::pencils {

class ErrorBudget {
public:
    // gamma: the scene's assumed_gamma map to linear light (v^gamma), or the legacy map of
    // scenes without gamma handling (their values are written as they are).
    ErrorBudget(double tolerance, double gamma, bool legacy);

    // Steps of the 8-bit output that an error `e` around the value `v` can move a channel by.
    double steps(double v, double e) const;
    // (A NaN error, from an unbounded term times a zero coefficient, is not within.)
    bool within(const Rgb& value, const Rgb& error) const {
        for (int k = 0; k < 3; ++k)
            if (!(error[k] <= 0.0) && steps(value[k], error[k]) > tolerance_) return false;
        return true;
    }
    // Whether an error e is within the tolerance around any value: a test without the value,
    // by the encoding's steepest slope (sRGB's 12.92 near black); false where that slope has no
    // bound (other gamma maps), leaving the decision to within().
    bool surelyWithin(double e) const { return identity_ && e * (255.0 * 12.92) <= tolerance_; }
    double tolerance() const { return tolerance_; }

private:
    double tolerance_, gamma_;
    bool legacy_, identity_;
    // Upper bounds of the sRGB encoding's slope on [i/1024, (i+1)/1024): the slope falls with
    // the value, so its value at the bin's start.
    std::array<double, 1025> slope_{};
    double toLinear(double v) const;
};

// An error bound as the float the image stores: the nearest float, one step up where rounding
// to nearest went below the bound, so that the stored value still bounds it; 0 for no error.
// The step is the next bit pattern, which for a non-negative finite float is nextafter(e, +inf)
// (libm's call cost 30 instructions a channel per pixel). For a finite bound >= 0.
inline float storedBound(double bound) {
    if (!(bound > 0.0)) return 0.0f;
    const float e = static_cast<float>(bound);
    return e < bound ? std::bit_cast<float>(std::bit_cast<std::uint32_t>(e) + 1u) : e;
}

} // namespace pencil::pencils
