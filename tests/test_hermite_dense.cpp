// The dense output's interpolants (reference/hermite_dense.h), against their error
// formulas: a Hermite interpolant of degree 2n - 1 through n points reproduces every
// polynomial of that degree, and for y = t^(2n) its error is exactly the product of the
// squared distances to the nodes (y^(2n) / (2n)! = 1).
#include <gtest/gtest.h>

#include <cmath>

#include "reference/hermite_dense.h"

namespace eulerlab {
namespace {

// A point of y(t) = c t^k (in every component, scaled per component) and its derivative.
HermitePoint power_point(double t, int k) {
    HermitePoint p;
    p.t = t;
    for (int c = 0; c < 4; ++c) {
        const double scale = 1.0 + c;
        p.y[c] = scale * std::pow(t, k);
        p.f[c] = k == 0 ? 0.0 : scale * k * std::pow(t, k - 1);
    }
    return p;
}

// Unequal steps, as an adaptive solver takes them; t away from 0 so that the values are
// not trivially small.
constexpr double kT[4] = {1.0, 1.13, 1.31, 1.42};

double node_product(double t, int n) {
    double w = 1.0;
    for (int i = 4 - n; i < 4; ++i) w *= (t - kT[i]) * (t - kT[i]);
    return w;
}

struct Interpolant {
    int points;  // n: degree 2n - 1
    State4 (*at)(int k, double t);
};

State4 cubic_at(int k, double t) { return hermite_cubic(power_point(kT[2], k), power_point(kT[3], k), t); }
State4 quintic_at(int k, double t) {
    return hermite_quintic(power_point(kT[1], k), power_point(kT[2], k), power_point(kT[3], k), t);
}
State4 septic_at(int k, double t) {
    return hermite_septic(power_point(kT[0], k), power_point(kT[1], k), power_point(kT[2], k), power_point(kT[3], k), t);
}

class HermiteDense : public ::testing::TestWithParam<Interpolant> {};

TEST_P(HermiteDense, ReproducesItsDegreeAndHasTheErrorFormulaOneAbove) {
    const Interpolant ip = GetParam();
    const int degree = 2 * ip.points - 1;
    for (int s = 0; s <= 10; ++s) {
        const double t = kT[2] + (kT[3] - kT[2]) * s / 10.0;  // over the last step
        for (int k = 0; k <= degree + 1; ++k) {
            const State4 got = ip.at(k, t);
            for (int c = 0; c < 4; ++c) {
                const double exact = (1.0 + c) * std::pow(t, k);
                // t^(degree+1) differs by exactly the node product (times the scale).
                const double expected = k == degree + 1 ? exact - (1.0 + c) * node_product(t, ip.points) : exact;
                EXPECT_NEAR(got[c], expected, 1e-12 * std::fabs(exact)) << "degree " << degree << ", t^" << k << ", s " << s;
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Interpolants, HermiteDense,
                         ::testing::Values(Interpolant{2, cubic_at}, Interpolant{3, quintic_at}, Interpolant{4, septic_at}),
                         [](const auto& p) { return "degree" + std::to_string(2 * p.param.points - 1); });

// At the nodes every interpolant returns the given values (the samples that fall on a step
// end are exact).
TEST(HermiteDenseNodes, ValuesAtTheStepEnds) {
    for (int k = 0; k <= 9; ++k) {
        for (double t : {kT[2], kT[3]}) {
            const State4 c = cubic_at(k, t), q = quintic_at(k, t), s = septic_at(k, t);
            for (int i = 0; i < 4; ++i) {
                const double exact = (1.0 + i) * std::pow(t, k);
                EXPECT_NEAR(c[i], exact, 1e-13 * exact);
                EXPECT_NEAR(q[i], exact, 1e-13 * exact);
                EXPECT_NEAR(s[i], exact, 1e-13 * exact);
            }
        }
    }
}

}  // namespace
}  // namespace eulerlab
