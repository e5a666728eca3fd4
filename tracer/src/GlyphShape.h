#pragma once
// A TrueType glyph extruded along z from 0 to its depth (POV-Ray 3.7's TrueType object,
// truetype.cpp): the outline's quadratic splines and lines swept into walls, and the outline
// itself as the front (z = 0) and back (z = depth) faces. A text object is a union of them.
#include "Primitive.h"

#include <vector>

namespace pencil::exact {

// Every hit with depth beyond POV-Ray's TTF_Tolerance (1e-6), unclipped (the caller clips).
void intersectGlyph(const Primitive& p, const Ray& ray, std::vector<Hit>& out);
// Whether a world point lies in the extruded outline (before the inverse flag).
bool insideGlyph(const Primitive& p, const Vec3& point);
// The world normal at a hit (POV-Ray stores it with the hit; here it is recomputed from the
// piece of the outline the hit's `part` names).
Vec3 glyphNormal(const Primitive& p, const Hit& hit);

} // namespace pencil::exact
