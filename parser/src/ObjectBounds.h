#pragma once
// World-space axis-aligned bounds of a parse-time object (for min_extent / max_extent).
#include "Value.h"

namespace pencil::sdl {

struct Bounds {
    Vec3 min, max;
};

// Infinite shapes (planes, quadrics) extend to POV-Ray's BOUND_HUGE/2 in every direction.
Bounds worldBounds(const ObjectNode& node);

} // namespace pencil::sdl
