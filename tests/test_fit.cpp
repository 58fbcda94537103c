// The fit module (studies/fit.h): the least-squares line and its standard errors against
// a hand-worked example, the power law recovering an exact C dt^p, and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "studies/fit.h"

namespace eulerlab {
namespace {

// x = 0..4, y = 1 3 2 5 4: mean x 2, mean y 3, Sxx = 10, Sxy = 8, so slope 0.8 and
// intercept 1.4; residuals -0.4 0.8 -1 1.2 -0.6, SSR = 3.6, s² = SSR/3 = 1.2;
// se(slope) = sqrt(s²/Sxx) = sqrt(0.12), se(intercept) = sqrt(s² (1/n + mx²/Sxx)) = sqrt(0.72).
TEST(Fit, LineMatchesTheHandWorkedExample) {
    const fit::Line l = fit::line({0, 1, 2, 3, 4}, {1, 3, 2, 5, 4});
    EXPECT_NEAR(l.slope, 0.8, 1e-14);
    EXPECT_NEAR(l.intercept, 1.4, 1e-14);
    EXPECT_NEAR(l.se_slope, std::sqrt(0.12), 1e-14);
    EXPECT_NEAR(l.se_intercept, std::sqrt(0.72), 1e-14);
    EXPECT_EQ(l.points, 5u);
}

TEST(Fit, PowerLawRecoversExponentAndConstant) {
    std::vector<double> dt, err;
    for (double h = 0.1; h > 1e-4; h /= 2.0) {
        dt.push_back(h);
        err.push_back(3.5 * std::pow(h, 4.0));
    }
    const fit::Power p = fit::power(dt, err);
    EXPECT_NEAR(p.p, 4.0, 1e-12);
    EXPECT_NEAR(p.c, 3.5, 1e-10);
    EXPECT_LT(p.se_p, 1e-12);
    EXPECT_NEAR(p.dt_for(3.5e-8), 0.01, 1e-12);
    for (double s : fit::local_slopes(dt, err)) EXPECT_NEAR(s, 4.0, 1e-12);
}

TEST(Fit, TooFewPointsGiveNaNAndBadInputThrows) {
    EXPECT_TRUE(std::isnan(fit::line({1.0}, {2.0}).slope));
    EXPECT_TRUE(std::isnan(fit::line({1.0, 1.0, 1.0}, {2.0, 3.0, 4.0}).slope));
    const fit::Line two = fit::line({0.0, 1.0}, {1.0, 3.0});
    EXPECT_DOUBLE_EQ(two.slope, 2.0);
    EXPECT_TRUE(std::isnan(two.se_slope));
    EXPECT_THROW(fit::power({0.1, 0.0}, {1.0, 2.0}), std::invalid_argument);
    EXPECT_THROW(fit::line({0.1}, {1.0, 2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace eulerlab
