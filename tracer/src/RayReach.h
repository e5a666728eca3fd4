#pragma once
// Whether a ray can meet an object within a depth, from the balls and boxes that hold its
// surface: the ray-by-ray test that rules out objects a pencil's cone only grazes.
#include "Primitive.h"

namespace pencil::pencils {

// False only if the ray cannot meet the surface of `p` at a depth in [0, far] (the depths
// Primitive::intersect gives, rounding included): a sphere outside its chord, an intersection
// outside the region its children share (balls of sphere children, boxes of bounded ones), a
// union or merge where it meets none of its children, anything else bounded outside its box;
// an object tested only for rays meeting its box (boxBounded), where the ray misses that box.
// Clipping and bounding only remove hits, so they are not needed for the answer.
bool mayMeet(const exact::Primitive& p, const exact::Ray& r, double far);

} // namespace pencil::pencils
