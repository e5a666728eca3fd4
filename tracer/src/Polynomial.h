#pragma once
// Real roots of polynomials up to degree 15, the way POV-Ray 3.7's Solve_Polynomial finds them
// for its quartic shapes (torus): so that a torus renders with the same roots, including the
// ones POV-Ray's choices drop.
//   - leading coefficients under 1e-10 are dropped (the degree falls);
//   - a constant term under `epsilon` times the linear one is taken as zero and its root (the
//     ray's own origin on the surface) is dropped with it;
//   - degree 3 and 4 use the closed forms (a trigonometric cubic; Ferrari's resolvent cubic for
//     the quartic), unless `sturm` is asked for or the coefficients span more than 1e12, when
//     Sturm sequences isolate the roots in [0, 1e7] and each is refined to 1e-12 relative.
//   - above degree 4 only Sturm sequences are used.
// The closed forms return every real root they find, negative ones included; Sturm returns
// only those in [0, 1e7].
namespace pencil::exact {

constexpr int kMaxPolyOrder = 15; // POV-Ray's poly: its binomial table ends at 15

// c[0] x^n + c[1] x^(n-1) + ... + c[n], n <= kMaxPolyOrder; roots has room for n values;
// returns how many.
int solvePolynomial(int n, const double* c, double* roots, bool sturm, double epsilon);

} // namespace pencil::exact
