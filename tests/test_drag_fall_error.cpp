// The leading drag-fall error terms of explicit and semi-implicit Euler
// (studies/drag_fall_error.h): G's limits, and the coefficients against a direct
// integration of both schemes at a small step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "reference/closed_forms.h"
#include "studies/drag_fall_error.h"

namespace eulerlab {
namespace {

TEST(DragFallError, GStartsAtZeroAndTendsToOneMinusLnTwo) {
    EXPECT_NEAR(drag_fall_error::g_function(1e-3), 1e-9 / 6.0, 1e-13);  // G ~ s³/6
    EXPECT_NEAR(drag_fall_error::g_function(40.0), 1.0 - std::log(2.0), 1e-12);
}

// Both schemes stepped by hand on v' = -g + (k/m) v², against the closed form: max |e_y|/h
// over the samples matches the predicted coefficients to O(h).
TEST(DragFallError, CoefficientsMatchBothEulerSchemes) {
    const double g = 9.8, vt = 29.0, c = g / (vt * vt), h = 1e-4, t_end = 10.0, every = 0.2;
    std::vector<double> times;
    for (int i = 0; i <= int(std::lround(t_end / every)); ++i) times.push_back(i * every);
    const drag_fall_error::Coefficients pred = drag_fall_error::leading_coefficients(vt, g, times);
    double ve = 0, ye = 0, vs = 0, ys = 0, worst_e = 0, worst_s = 0;
    const long long n = std::llround(t_end / h), per = std::llround(every / h);
    for (long long k = 1; k <= n; ++k) {
        ye += h * ve;                       // explicit Euler: position with the old velocity
        ve += h * (-g + c * ve * ve);
        vs += h * (-g + c * vs * vs);       // semi-implicit: the new velocity
        ys += h * vs;
        if (k % per != 0) continue;
        const double y = closed_form::drag_fall_position(0.0, vt, g, double(k) * h);
        worst_e = std::max(worst_e, std::fabs(ye - y) / h);
        worst_s = std::max(worst_s, std::fabs(ys - y) / h);
    }
    EXPECT_NEAR(worst_e / pred.explicit_euler, 1.0, 2e-3);
    EXPECT_NEAR(worst_s / pred.semi_implicit, 1.0, 2e-3);
    EXPECT_NEAR(pred.ratio(), 2.75, 0.01);
}

}  // namespace
}  // namespace eulerlab
