#include "GlyphShape.h"

#include <cmath>

namespace pencil::exact {

namespace {

constexpr double kTtfTolerance = 1e-6; // POV-Ray's TTF_Tolerance
constexpr double kCoeffLimit = 1e-20;  // its COEFF_LIMIT (solve_quad)
constexpr int kFront = 1, kBack = 2, kWall = 3; // Hit::part: the faces, then kWall + point index

Vec3 objectPoint(const Transform& t, const Vec3& p) { return t.inverse.block<3, 3>(0, 0) * p + t.inverse.block<3, 1>(0, 3); }
Vec3 objectVector(const Transform& t, const Vec3& v) { return t.inverse.block<3, 3>(0, 0) * v; }
Vec3 worldNormal(const Transform& t, const Vec3& n) { return (t.inverse.block<3, 3>(0, 0).transpose() * n).normalized(); }

// The roots in [lo, hi] of x[0] s^2 - x[1] s + x[2]... as POV-Ray's TrueType::solve_quad takes
// its coefficients: a = x[0], b = -x[1], c = x[2], roots (b +- sqrt(b^2 - 4ac)) / 2a, the `+`
// root first; a discriminant under 1e-10 has none; a near-zero a gives the linear root c / b.
int solveQuad(const double* x, double* roots, double lo, double hi) {
    const double a = x[0], b = -x[1], c = x[2];
    if (std::abs(a) < kCoeffLimit) {
        if (std::abs(b) < kCoeffLimit) return 0;
        const double q = c / b;
        if (q >= lo && q <= hi) {
            roots[0] = q;
            return 1;
        }
        return 0;
    }
    double d = b * b - 4.0 * a * c;
    if (d < kEpsilon) return 0;
    d = std::sqrt(d);
    const double t = 2.0 * a;
    int n = 0;
    double q = (b + d) / t;
    if (q >= lo && q <= hi) roots[n++] = q;
    q = (b - d) / t;
    if (q >= lo && q <= hi) roots[n++] = q;
    return n;
}

// A piece of a contour: POV-Ray's walk over the points (GlyphIntersect, Inside_Glyph). Point
// j on the curve ends a line from the last end; off the curve it is the control point of a
// quadratic from the last end to the next point, or to the midpoint with the next point where
// that is off the curve too (the implied on-curve point); the last point closes on the first.
struct Piece {
    bool line = true;
    double x0, y0, x1, y1, x2, y2;
};

template <class Visit>
void forEachPiece(const GlyphContour& c, Visit visit) {
    const std::vector<double>& xv = c.x;
    const std::vector<double>& yv = c.y;
    const std::size_t m = xv.size() - 1; // the count; point m repeats point 0
    double x0 = xv[0], y0 = yv[0];
    for (std::size_t j = 1; j <= m; ++j) {
        Piece p{};
        p.x0 = x0;
        p.y0 = y0;
        p.x1 = xv[j];
        p.y1 = yv[j];
        if (c.onCurve[j]) {
            p.line = true;
            visit(p, j);
            x0 = p.x1;
            y0 = p.y1;
        } else {
            p.line = false;
            if (j == m) {
                p.x2 = xv[0];
                p.y2 = yv[0];
            } else {
                p.x2 = xv[j + 1];
                p.y2 = yv[j + 1];
                if (!c.onCurve[j + 1]) {
                    p.x2 = 0.5 * (p.x1 + p.x2);
                    p.y2 = 0.5 * (p.y1 + p.y2);
                }
            }
            visit(p, j);
            x0 = p.x2;
            y0 = p.y2;
        }
    }
}

// Inside_Glyph: the parity of the outline's crossings of the ray from (x, y) toward +x, with
// POV-Ray's rules for lines (a horizontal edge never counts; an edge wholly to the right
// counts; otherwise the crossing's x) and for splines (roots at the ends kept only where the
// spline goes on through y).
bool insideOutline(const Glyph& g, double x, double y) {
    int crossings = 0;
    for (const GlyphContour& c : g.contours) {
        if (c.x.size() < 2) continue;
        forEachPiece(c, [&](const Piece& p, std::size_t) {
            if (p.line) {
                const double x0 = p.x0, y0 = p.y0, x1 = p.x1, y1 = p.y1;
                if (y0 == y1) return;
                const bool qi = y0 < y, qj = y1 < y;
                if (qi == qj) return;
                const bool ri = x0 > x, rj = x1 > x;
                if (ri && rj) {
                    ++crossings;
                    return;
                }
                if (!ri && !rj) return;
                const double m = (y1 - y0) / (x1 - x0);
                const double b = (y1 - y) - m * (x1 - x);
                if (b / m < kEpsilon) ++crossings;
                return;
            }
            const double y0 = p.y0, y1 = p.y1, y2 = p.y2;
            if ((y0 < y && y1 < y && y2 < y) || (y0 > y && y1 > y && y2 > y)) return;
            const double yt[3] = {y0 - 2.0 * y1 + y2, 2.0 * (y1 - y0), y0 - y};
            double roots[2];
            int k = solveQuad(yt, roots, 0.0, 1.0);
            for (int ri = 0; ri < k;) {
                bool drop = false;
                if (roots[ri] <= kEpsilon) drop = (y <= y0 && y < y1) || (y >= y0 && y > y1);
                else if (roots[ri] >= 1.0 - kEpsilon) drop = (y < y2 && y < y1) || (y > y2 && y > y1);
                if (drop) {
                    --k;
                    if (k > ri) roots[ri] = roots[ri + 1];
                    continue;
                }
                ++ri;
            }
            const double xt[3] = {p.x0 - 2.0 * p.x1 + p.x2, 2.0 * (p.x1 - p.x0), p.x0};
            for (int i = 0; i < k; ++i) {
                const double t = roots[i];
                if ((xt[0] * t + xt[1]) * t + xt[2] > x) ++crossings;
            }
        });
    }
    return (crossings & 1) != 0;
}

} // namespace

void intersectGlyph(const Primitive& prim, const Ray& ray, std::vector<Hit>& out) {
    // POV-Ray splits a text object's union into its bounding hierarchy, so a ray that misses a
    // glyph's box never tests the glyph; the box test here does the same for every glyph.
    // (Its box in glyph space: corner1, corner2.)
    const Glyph& g = *prim.glyph;
    const double depth = prim.glyphDepth;
    const Vec3 P = objectPoint(prim.transform, ray.origin);
    const Vec3 D = objectVector(prim.transform, ray.direction); // not normalised: t is the ray's depth
    const Vec3 inv(1.0 / D.x(), 1.0 / D.y(), 1.0 / D.z());
    if (!Aabb{prim.corner1, prim.corner2}.hit(P, inv, kBoundHuge)) return;
    auto hit = [&](double t, int part) { out.push_back(Hit{t, ray.origin + t * ray.direction, &prim, part}); };
    // GetZeroOneHits: the faces z = 0 and z = depth where the outline holds the point.
    if (std::abs(D.z()) >= kEpsilon) {
        double t = -P.z() / D.z();
        double t0 = -1.0, t1 = -1.0;
        if (insideOutline(g, P.x() + t * D.x(), P.y() + t * D.y())) t0 = t;
        t += depth / D.z();
        if (insideOutline(g, P.x() + t * D.x(), P.y() + t * D.y())) t1 = t;
        if (t0 > 0.0 && t0 > kTtfTolerance) hit(t0, kFront);
        if (t1 > 0.0 && t1 > kTtfTolerance) hit(t1, kBack);
    }
    // The walls, where the ray's projection onto the x-y plane crosses the outline and z lies
    // within the extrusion; depth from whichever of x and y the ray moves along.
    if (std::abs(D.x()) < kEpsilon && std::abs(D.y()) < kEpsilon) return;
    const bool alongX = std::abs(D.x()) >= kEpsilon;
    const double a = D.y(), b = -D.x(), c = P.y() * D.x() - P.x() * D.y();
    int base = 0; // the index of the contour's first point among all the glyph's points
    for (const GlyphContour& contour : g.contours) {
        if (contour.x.size() >= 2) {
            forEachPiece(contour, [&](const Piece& p, std::size_t j) {
                const int part = kWall + base + static_cast<int>(j);
                if (p.line) {
                    const double d0 = p.x1 - p.x0, d1 = p.y1 - p.y0;
                    const double den = d1 * D.x() - d0 * D.y();
                    if (std::abs(den) < kEpsilon) return;
                    double s = (D.x() * (P.y() - p.y0) - D.y() * (P.x() - p.x0)) / den;
                    if (s < 0.0 || s > 1.0) return;
                    const double t = alongX ? ((p.x0 + s * d0) - P.x()) / D.x() : ((p.y0 + s * d1) - P.y()) / D.y();
                    const double z = P.z() + t * D.z();
                    if (z >= 0 && z <= depth && t > kTtfTolerance) hit(t, part);
                    return;
                }
                const double xt2 = p.x0 - 2.0 * p.x1 + p.x2, xt1 = 2.0 * (p.x1 - p.x0), xt0 = p.x0;
                const double yt2 = p.y0 - 2.0 * p.y1 + p.y2, yt1 = 2.0 * (p.y1 - p.y0), yt0 = p.y0;
                const double C[3] = {a * xt2 + b * yt2, a * xt1 + b * yt1, a * xt0 + b * yt0 + c};
                double S[2];
                const int k = solveQuad(C, S, 0.0, 1.0);
                for (int l = 0; l < k; ++l) {
                    const double s = S[l];
                    const double t = alongX ? ((s * s * xt2 + s * xt1 + xt0) - P.x()) / D.x()
                                            : ((s * s * yt2 + s * yt1 + yt0) - P.y()) / D.y();
                    const double z = P.z() + t * D.z();
                    if (z >= 0 && z <= depth && t > kTtfTolerance) hit(t, part);
                }
            });
        }
        base += static_cast<int>(contour.x.size());
    }
}

bool insideGlyph(const Primitive& prim, const Vec3& point) {
    const Vec3 q = objectPoint(prim.transform, point);
    return q.z() >= 0.0 && q.z() <= prim.glyphDepth && insideOutline(*prim.glyph, q.x(), q.y());
}

Vec3 glyphNormal(const Primitive& prim, const Hit& hit) {
    if (hit.part == kFront) return worldNormal(prim.transform, Vec3(0, 0, -1));
    if (hit.part == kBack) return worldNormal(prim.transform, Vec3(0, 0, 1));
    // The wall's piece: its contour and point, then its tangent there. A spline's parameter is
    // the one whose point is nearest the hit (from the roots of x(s) = x and y(s) = y), which is
    // the parameter the intersection found, up to rounding.
    const Vec3 q = objectPoint(prim.transform, hit.point);
    int index = hit.part - kWall;
    Vec3 n(0, 0, 1);
    for (const GlyphContour& contour : prim.glyph->contours) {
        const int size = static_cast<int>(contour.x.size());
        if (index >= size) {
            index -= size;
            continue;
        }
        forEachPiece(contour, [&](const Piece& p, std::size_t j) {
            if (static_cast<int>(j) != index) return;
            if (p.line) {
                n = Vec3(p.y1 - p.y0, -(p.x1 - p.x0), 0.0);
                return;
            }
            const double xt2 = p.x0 - 2.0 * p.x1 + p.x2, xt1 = 2.0 * (p.x1 - p.x0), xt0 = p.x0;
            const double yt2 = p.y0 - 2.0 * p.y1 + p.y2, yt1 = 2.0 * (p.y1 - p.y0), yt0 = p.y0;
            double best = 0.5, bestDistance = INFINITY;
            auto consider = [&](double s) {
                if (!(s >= -1e-9 && s <= 1.0 + 1e-9)) return;
                const double dx = (xt2 * s + xt1) * s + xt0 - q.x(), dy = (yt2 * s + yt1) * s + yt0 - q.y();
                const double d = dx * dx + dy * dy;
                if (d < bestDistance) {
                    bestDistance = d;
                    best = s;
                }
            };
            for (int axis = 0; axis < 2; ++axis) {
                const double A = axis ? yt2 : xt2, B = axis ? yt1 : xt1, C0 = (axis ? yt0 : xt0) - (axis ? q.y() : q.x());
                if (std::abs(A) < 1e-300) {
                    if (B != 0.0) consider(-C0 / B);
                    continue;
                }
                const double disc = B * B - 4.0 * A * C0;
                const double r = std::sqrt(std::max(disc, 0.0));
                consider((-B + r) / (2.0 * A));
                consider((-B - r) / (2.0 * A));
            }
            n = Vec3(2.0 * yt2 * best + yt1, -2.0 * xt2 * best - xt1, 0.0);
        });
        break;
    }
    return worldNormal(prim.transform, n);
}

} // namespace pencil::exact
