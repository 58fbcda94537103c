// The exponential growth rate of a small separation between two runs of a chaotic scene
// (a finite-time Lyapunov-like exponent of the ensemble), from the log of the separation
// against time, and the horizon it predicts for a perturbation of a given size.
#pragma once

#include <cstddef>
#include <vector>

namespace eulerlab {

struct GrowthFit {
    double rate = 0.0;       // 1/s: λ, slope of ln(separation) against time (NaN if no range)
    double rate_se = 0.0;    // 1/s: its standard error from the fit's residuals
    double t_begin = 0.0, t_end = 0.0;  // s: the fitted range (first and last sample used)
    std::size_t points = 0;
    double horizon = 0.0;    // s: ln(threshold / delta0) / λ, the time λ needs to grow delta0 to threshold
};

// Fits ln(separation[k]) = a + λ t[k] by least squares over the growth phase, separation
// (m) being the ensemble's median over particles at t[k], delta0 its start. The rule: the
// range runs from the first sample at 1.25·delta0 or more (before that particles fly
// free and the separation does not grow; it grows at bounces off the convex obstacles)
// to the first sample at half the largest separation of the run, or at `threshold` if
// that comes first (after that the growth saturates: particles come to rest and their
// separation freezes or shrinks, or it reaches the scene's size); when the largest is
// the last sample the run ended still growing, and the range runs to the end (or the
// threshold). Fewer than 3 samples in the range, or a largest separation below
// 2.5·delta0: rate NaN.
GrowthFit fit_growth_rate(const std::vector<double>& t, const std::vector<double>& separation, double delta0,
                          double threshold);

}  // namespace eulerlab
