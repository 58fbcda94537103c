// The closed forms behind the tunnelling and restitution studies (studies/study_geometry.h),
// each checked against a direct computation that does not use the formula.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/rng.h"
#include "studies/study_geometry.h"

namespace eulerlab {
namespace {

using namespace geometry;

constexpr double R = 20.0, r = 0.1;

TEST(TunnelGeometry, DetectProbabilityLimits) {
    const double Rt = R + r;
    EXPECT_DOUBLE_EQ(discrete_detect_probability(0.0, Rt, 1.0), 1.0);         // step far shorter than the chord
    EXPECT_DOUBLE_EQ(discrete_detect_probability(0.0, Rt, 4.0 * Rt), 0.25);   // half chord Rt over 4 Rt
    EXPECT_DOUBLE_EQ(discrete_detect_probability(Rt, Rt, 1.0), 0.0);          // grazing: no chord
    EXPECT_DOUBLE_EQ(discrete_tunnel_probability(Rt + 1.0, Rt, Rt, 100.0), 0.0);  // misses: nothing to tunnel
    EXPECT_DOUBLE_EQ(head_on_onset_ratio(R, r, 0.0), Rt / (2.0 * R));
    EXPECT_EQ(discrete_tunnel_probability(0.0, Rt, Rt, Rt), 0.0);             // at the onset
    EXPECT_GT(discrete_tunnel_probability(0.0, Rt, Rt, Rt * (1.0 + 1e-9)), 0.0);  // just past it
}

// The detection rule applied directly to a lattice of start-of-step positions: respond
// at the first sample that overlaps the widened disc while x < cx (approaching along +x).
bool lattice_detects(double b, double Rt, double L, double phase) {
    const double x0 = -Rt - phase * L;  // centre at the origin, first sample outside
    for (int k = 0; x0 + k * L <= Rt; ++k) {
        const double x = x0 + k * L;
        if (x * x + b * b <= Rt * Rt && x < 0.0) return true;
    }
    return false;
}

// Stratified phases: the measured detection fraction must be within 2/N of min(1, h/L).
TEST(TunnelGeometry, HalfChordRuleMatchesTheLattice) {
    Rng rng(7);
    const int N = 4000;
    for (double tol : {0.0, 1.0}) {
        const double Rt = R + r + tol;
        for (double L : {3.0, 15.0, 20.0, 41.0, 200.0}) {
            for (double b : {0.0, 5.0, 15.0, 19.9}) {
                int hits = 0;
                for (int k = 0; k < N; ++k) hits += lattice_detects(b, Rt, L, (k + rng.uniform_real(0.0, 1.0)) / N);
                EXPECT_NEAR(double(hits) / N, discrete_detect_probability(b, Rt, L), 2.0 / N)
                    << "tol " << tol << " L " << L << " b " << b;
            }
        }
    }
}

// The beam average against a midpoint-rule integral of 1 - min(1, h(b)/L) over b.
TEST(TunnelGeometry, BeamAverageMatchesNumericalIntegral) {
    const double reach = R + r;
    for (double tol : {0.0, 1.0}) {
        for (double L : {2.0, 10.0, 19.0, 20.1, 21.0, 40.0, 400.0}) {
            const int n = 200000;
            double sum = 0.0;
            for (int k = 0; k < n; ++k)
                sum += discrete_tunnel_probability((k + 0.5) * reach / n, reach, reach + tol, L);
            EXPECT_NEAR(beam_tunnel_fraction(reach, reach + tol, L), sum / n, 1e-6) << "tol " << tol << " L " << L;
        }
    }
}

// Semi-implicit Euler under constant gravity: E* is constant step after step, the plain
// energy is not.
TEST(BounceGeometry, ModifiedEnergyIsConservedBySemiImplicitEuler) {
    const double g = -9.8, dt = 0.05;
    double y = 10.0, vx = 1.5, vy = 3.0;
    const double e0 = modified_energy(1.0, y, vx, vy, g, dt), p0 = plain_energy(1.0, y, vx, vy, g);
    double plain_change = 0.0;
    for (int k = 0; k < 200; ++k) {
        vy += g * dt;
        y += vy * dt;
        EXPECT_NEAR(modified_energy(1.0, y, vx, vy, g, dt), e0, 1e-9);  // rounding of ~5 kJ terms over 200 steps
        plain_change = std::max(plain_change, std::fabs(plain_energy(1.0, y, vx, vy, g) - p0));
    }
    EXPECT_GT(plain_change, 1e-3);
}

// The samples of a free flight lie on the parabola whose apex arc_apex_height gives: the
// highest sample is at most |g| dt²/8 below it, and a drop from rest has its apex |g| dt²/8
// above the start.
TEST(BounceGeometry, ArcApexBoundsTheSamples) {
    const double g = -9.8, dt = 0.1, line = 0.0;
    EXPECT_NEAR(arc_apex_height(5.0, 0.0, line, g, dt), 5.0 + 9.8 * dt * dt / 8.0, 1e-12);
    double y = 0.3, vy = 7.0, top = y;
    const double apex = arc_apex_height(y, vy, line, g, dt);
    for (int k = 0; k < 30; ++k) {
        vy += g * dt;
        y += vy * dt;
        top = std::max(top, y);
        EXPECT_NEAR(arc_apex_height(y, vy, line, g, dt), apex, 1e-12);
    }
    EXPECT_LE(top, apex + 1e-12);
    EXPECT_GE(top, apex - 9.8 * dt * dt / 8.0 - 1e-12);
}

TEST(BounceGeometry, ReboundHeightOfAFlightThatOnlyDescends) {
    const double g = -9.8, dt = 0.1;
    // Rising flight: the apex belongs to it.
    EXPECT_DOUBLE_EQ(rebound_height(0.2, 3.0, 0.0, g, dt, 0.0), arc_apex_height(0.2, 3.0, 0.0, g, dt));
    // At rest on the line and about to fall: no rebound.
    EXPECT_DOUBLE_EQ(rebound_height(0.0, 0.0, 0.0, g, dt, 0.0), 0.0);
    // A flight that began dt before the sample at y = 0 with vy0 = 0.3 (then one gravity
    // kick): the parabola's apex lies before that start, so the start is the top: 0.
    const double vy = 0.3 + g * dt, y = vy * dt;
    EXPECT_NEAR(rebound_height(y, vy, 0.0, g, dt, dt), 0.0, 1e-15);
    // The same flight sampled with a large start speed: its apex lies ahead.
    const double vy2 = 5.0 + g * dt, y2 = vy2 * dt;
    EXPECT_NEAR(rebound_height(y2, vy2, 0.0, g, dt, dt), (5.0 - 0.5 * 9.8 * dt) * (5.0 - 0.5 * 9.8 * dt) / 19.6,
                1e-12);
}

// A drop from rest at drop_height_for_phase crosses the line at that fraction of step K.
TEST(BounceGeometry, DropHeightSetsThePhaseOfImpact) {
    const double g = 9.8;
    for (double dt : {0.001, 0.01, 0.1}) {
        for (double phase : {0.05, 0.5, 0.95}) {
            const int K = 12;
            double y = drop_height_for_phase(K, phase, g, dt), vy = 0.0, prev = y;
            int k = 0;
            while (y > 0.0) {
                prev = y;
                vy -= g * dt;
                y += vy * dt;
                ++k;
            }
            EXPECT_EQ(k, K);
            EXPECT_NEAR(prev / (prev - y), phase, 1e-9);
        }
    }
}

TEST(BounceGeometry, ZenoTimeAndTheRestRule) {
    const double H = 10.0, g = 9.8, t1 = std::sqrt(2.0 * H / g);
    EXPECT_NEAR(zeno_time(H, 0.5, g), 3.0 * t1, 1e-12);
    // A rest speed above the first rebound: rest at the first impact.
    EXPECT_NEAR(ideal_rest_time(H, 0.5, g, 100.0), t1, 1e-12);
    // Rest after exactly two flights: rebounds 0.5 v1, 0.25 v1, 0.125 v1 < v_rest < 0.25 v1.
    EXPECT_NEAR(ideal_rest_time(H, 0.5, g, 0.2 * g * t1), t1 + 2.0 * t1 * (0.5 + 0.25), 1e-12);
    // A vanishing rest speed approaches the Zeno time from below.
    const double t = ideal_rest_time(H, 0.5, g, 1e-9);
    EXPECT_LT(t, zeno_time(H, 0.5, g));
    EXPECT_NEAR(t, zeno_time(H, 0.5, g), 1e-8);
}

}  // namespace
}  // namespace eulerlab

namespace eulerlab {
namespace {

// The missed share of a uniform beam, tol = 0: 1 - pi/4 at rho = v dt/(R + r) = 1, and the
// closed form 1 - pi/(4 rho) beyond; the step for 1 % is rho = 0.24 (to two digits).
TEST(StudyGeometry, BeamMissedShareClosedForms) {
    using namespace geometry;
    const double reach = 20.1;
    EXPECT_NEAR(beam_tunnel_fraction(reach, reach, reach), 1.0 - M_PI / 4.0, 1e-12);
    EXPECT_NEAR(beam_tunnel_fraction(reach, reach, 3.0 * reach), 1.0 - M_PI / 12.0, 1e-12);
    const double rho1 = step_length_for_beam_fraction(reach, reach, 0.01) / reach;
    EXPECT_NEAR(rho1, 0.24, 0.005);
    EXPECT_NEAR(beam_tunnel_fraction(reach, reach, rho1 * reach), 0.01, 1e-12);
    const double rho01 = step_length_for_beam_fraction(reach, reach, 0.001) / reach;
    EXPECT_LT(rho01, rho1);
    EXPECT_NEAR(beam_tunnel_fraction(reach, reach, rho01 * reach), 0.001, 1e-12);
    // A wider detection disc (tolerance) lets a longer step through at the same share.
    EXPECT_GT(step_length_for_beam_fraction(reach, reach + 1.0, 0.01), rho1 * reach);
}

}  // namespace
}  // namespace eulerlab
