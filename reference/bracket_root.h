// A bracketing root finder (Brent's method: inverse quadratic interpolation, secant and
// bisection, never leaving the bracket), for event location on a dense output.
#pragma once

#include <functional>

namespace eulerlab {

struct Bracket {
    double lo, hi;      // f(lo) and f(hi) have opposite signs (or one is zero)
    double f_lo, f_hi;
};

// Event functions are zero on the boundary itself, and a boundary is crossed when the
// function becomes negative (or, for a turning point, non-negative): zero belongs to the
// positive side. Mapping an exact zero to the smallest positive number keeps root finders
// from stopping at a touch (a particle that starts on a surface) instead of the crossing.
inline double zero_as_positive(double g) { return g == 0.0 ? 4.9406564584124654e-324 : g; }

// Shrinks the bracket until hi - lo <= tol. Returns the final bracket: the root lies in
// [lo, hi], `hi` is on the far side of the sign change (f(hi) has the sign f(hi) had).
Bracket brent_bracket(const std::function<double(double)>& f, Bracket b, double tol, int max_iter = 200);

}  // namespace eulerlab
