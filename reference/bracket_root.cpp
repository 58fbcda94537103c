#include "reference/bracket_root.h"

#include <cmath>

namespace eulerlab {

// Brent (1973), "Algorithms for Minimization without Derivatives", ch. 4: b is the best
// estimate, [b, c] always brackets the root (f(b), f(c) of opposite signs), a is the
// previous b. Each step tries inverse quadratic (or secant) interpolation and falls back
// to bisection when the interpolated point is not well inside the bracket.
Bracket brent_bracket(const std::function<double(double)>& f, Bracket in, double tol, int max_iter) {
    if (in.f_lo == 0.0) return {in.lo, in.lo, 0.0, 0.0};
    if (in.f_hi == 0.0) return {in.hi, in.hi, 0.0, 0.0};
    const bool lo_positive = in.f_lo > 0.0;
    double a = in.lo, fa = in.f_lo;
    double b = in.hi, fb = in.f_hi;
    double c = a, fc = fa;
    double d = b - a, e = d;
    for (int it = 0; it < max_iter; ++it) {
        if ((fb > 0.0) == (fc > 0.0)) {  // keep the bracket [b, c]
            c = a;
            fc = fa;
            d = e = b - a;
        }
        if (std::fabs(fc) < std::fabs(fb)) {  // b is the better end
            a = b; fa = fb;
            b = c; fb = fc;
            c = a; fc = fa;
        }
        const double half = 0.5 * (c - b);
        if (std::fabs(half) <= 0.5 * tol || fb == 0.0) break;
        double step = half;  // bisection unless interpolation is acceptable
        if (std::fabs(e) >= 0.5 * tol && std::fabs(fa) > std::fabs(fb)) {
            double p, q;
            const double s = fb / fa;
            if (a == c) {  // secant
                p = 2.0 * half * s;
                q = 1.0 - s;
            } else {       // inverse quadratic interpolation
                const double qa = fa / fc, r = fb / fc;
                p = s * (2.0 * half * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if (p > 0.0) q = -q; else p = -p;
            if (2.0 * p < std::fmin(3.0 * half * q - std::fabs(0.5 * tol * q), std::fabs(e * q))) {
                e = d;
                d = p / q;
                step = d;
            }
        }
        if (step == half) e = d = half;
        a = b;
        fa = fb;
        b += std::fabs(step) > 0.5 * tol ? step : (half > 0.0 ? 0.5 * tol : -0.5 * tol);
        fb = f(b);
    }
    if (fb == 0.0) return {b, b, 0.0, 0.0};
    // Orient the final bracket like the input: lo keeps the sign of f(lo).
    if ((fb > 0.0) == lo_positive) return {b, c, fb, fc};
    return {c, b, fc, fb};
}

}  // namespace eulerlab
