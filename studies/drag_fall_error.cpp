#include "studies/drag_fall_error.h"

#include <cmath>

namespace eulerlab::drag_fall_error {

double g_function(double s) {
    // ln cosh s = s + log1p(exp(-2s)) - ln 2, without overflow.
    const double ln_cosh = s + std::log1p(std::exp(-2.0 * s)) - std::log(2.0);
    return std::tanh(s) * ln_cosh - s + std::tanh(s);
}

Coefficients leading_coefficients(double vt, double g, const std::vector<double>& times) {
    Coefficients c;
    for (double t : times) {
        const double s = g * t / vt;
        const double half = 0.5 * std::tanh(s), big_g = g_function(s);
        const double ex = vt * std::fabs(half - big_g), si = vt * std::fabs(half + big_g);
        if (ex > c.explicit_euler) { c.explicit_euler = ex; c.t_explicit = t; }
        if (si > c.semi_implicit) { c.semi_implicit = si; c.t_semi_implicit = t; }
    }
    return c;
}

}  // namespace eulerlab::drag_fall_error
