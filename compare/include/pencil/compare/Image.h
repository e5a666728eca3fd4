#pragma once
// An image in linear light, as the comparison sees it: whatever file it came from is decoded
// first, so that differences and error bounds are measured in the renderer's working space.
#include <stdexcept>
#include <string>
#include <vector>

namespace pencil {

struct LinearImage {
    int width = 0, height = 0;
    std::vector<float> rgb;   // 3*w*h linear values, row 0 at the top, channels r, g, b
    std::vector<float> error; // empty or 3*w*h: the renderer's predicted error bound per channel
    int bits = 8;             // source bits per channel: 8 or 16 (PNG), 16 or 32 (EXR half or float)
    bool srgb = true;         // the source was sRGB-encoded (false: linear, or a float format)
    bool floatingPoint = false; // the source stored floats (EXR), so its quanta are units in the last place

    std::size_t index(int x, int y) const { return 3 * (static_cast<std::size_t>(y) * width + x); }
};

// Bad image files, unknown formats, mismatched sizes: what() names the file and the problem.
// A std::exception, so that any command reading images reports it instead of terminating.
struct ImageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace pencil
