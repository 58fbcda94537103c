// Least-squares fits of the studies (observed order, error constant, extrapolation), on
// Eigen: a straight line y = a + b x with the standard errors of a and b from the
// residual variance, and on top of it the power law err = C dt^p as the line
// log(err) = log C + p log(dt).
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

namespace eulerlab::fit {

inline constexpr double not_fitted = std::numeric_limits<double>::quiet_NaN();

struct Line {
    double intercept = not_fitted, slope = not_fitted;        // y = intercept + slope x
    double se_intercept = not_fitted, se_slope = not_fitted;  // standard errors (NaN below 3 points)
    std::size_t points = 0;
    double at(double x) const { return intercept + slope * x; }
};

// Ordinary least squares of y on x (x and y of equal size). With fewer than two points, or
// every x equal, everything is NaN; with two points the standard errors are NaN (no
// residual degree of freedom). Standard errors: s² = SSR/(n-2), cov = s² (XᵀX)⁻¹.
Line line(const std::vector<double>& x, const std::vector<double>& y);

// err = C dt^p fitted as log(err) = log C + p log(dt). The error constant's standard error
// follows from that of log C to first order: se(C) = C se(log C).
struct Power {
    double p = not_fitted, se_p = not_fitted;
    double c = not_fitted, se_c = not_fitted;  // C in the units of err over dt^p
    double log_c = not_fitted, se_log_c = not_fitted;
    std::size_t points = 0;
    double at(double dt) const;             // C dt^p
    double dt_for(double err) const;        // the dt at which C dt^p = err: (err / C)^(1/p)
};

// Positive dt and err only (a non-positive value is a caller's error: std::invalid_argument).
Power power(const std::vector<double>& dt, const std::vector<double>& err);

// Slopes d log(err) / d log(dt) between neighbouring points, in the given order (n - 1 values).
std::vector<double> local_slopes(const std::vector<double>& dt, const std::vector<double>& err);

}  // namespace eulerlab::fit
