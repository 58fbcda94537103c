// A bracketing root finder (Brent's method: inverse quadratic interpolation, secant and
// bisection, never leaving the bracket), for event location on a dense output.
#pragma once

#include <functional>

namespace eulerlab {

struct Bracket {
    double lo, hi;      // f(lo) and f(hi) have opposite signs (or one is zero)
    double f_lo, f_hi;
};

// Shrinks the bracket until hi - lo <= tol. Returns the final bracket: the root lies in
// [lo, hi], `hi` is on the far side of the sign change (f(hi) has the sign f(hi) had).
Bracket brent_bracket(const std::function<double(double)>& f, Bracket b, double tol, int max_iter = 200);

}  // namespace eulerlab
