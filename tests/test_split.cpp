// Split contacts (sim/split_contacts.h) against closed forms: energy at e = 1 over a
// hundred bounces from 16 phases of the step, the time of rest of the Zeno sequence,
// head-on and glancing obstacle hits, and a Zeno cascade inside one step that ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/first_entry.h"
#include "sim/split_contacts.h"
#include "tests/sim_fixtures.h"

namespace eulerlab {
namespace {

using test::one_particle;

constexpr double G = 100.0, r = 0.1, g = 9.8, Yc = G + r;

Scene ground_scene(IntegratorKind k, double dt, double e, double height, double v0, double t_end) {
    Scene s = one_particle({50.0, Yc + height}, {0.0, v0}, dt, t_end);
    s.gravity = GravityDef{};
    s.ground = GroundDef{G, e};
    s.run.integrator = k;
    s.run.collisions = CollisionMode::split;
    s.run.response = ResponseMode::impulse;
    return s;
}

double energy(const World<double>& w) {
    const double vx = w.state.vx[0], vy = w.state.vy[0];
    return 0.5 * (vx * vx + vy * vy) + g * (w.state.y[0] - Yc);
}

struct EnergyChange {
    double min = 1e300, max = -1e300;  // relative change of KE + PE over the run, per phase
    std::size_t fewest_bounces = ~std::size_t(0);
};

// Gravity only, e = 1, dt = 0.01 s, 300 s from 10 m, v0 = -k g dt/16 (k = 0..15): the 16
// phases of the step at which the bounces happen. The extreme of E/E0 - 1 over all steps.
EnergyChange energy_over_phases(IntegratorKind k) {
    constexpr double dt = 0.01, t_end = 300.0;
    EnergyChange out;
    for (int phase = 0; phase < 16; ++phase) {
        const Scene s = ground_scene(k, dt, 1.0, 10.0, -phase * g * dt / 16.0, t_end);
        const Plan<double> p = compile_plan<double>(s);
        World<double> w = make_world(p, true);
        const double e0 = energy(w);
        double worst = 0.0;
        for (long long n = 0; n < std::llround(t_end / dt); ++n) {
            step(w);
            const double d = energy(w) / e0 - 1.0;
            if (std::fabs(d) > std::fabs(worst)) worst = d;
        }
        out.min = std::min(out.min, worst);
        out.max = std::max(out.max, worst);
        out.fewest_bounces = std::min(out.fewest_bounces, w.events.size());
    }
    return out;
}

// Heun and RK4 are exact for constant acceleration, so only the rounding of the contact
// time and of the steps is left.
TEST(SplitContacts, EnergyAtE1KeptByHeunAndRk4OverSixteenPhases) {
    for (IntegratorKind k : {IntegratorKind::heun, IntegratorKind::rk4}) {
        const EnergyChange c = energy_over_phases(k);
        EXPECT_LE(std::max(std::fabs(c.min), std::fabs(c.max)), 1e-8) << to_string(k);
        EXPECT_GE(c.fewest_bounces, 100u) << to_string(k);
    }
}

// The Euler family with split: measured, not bounded (the path of one step is not the
// parabola, so the contact state is not the free flight's). Printed for the record; the
// test only requires the runs to finish with finite energy.
TEST(SplitContacts, EnergyAtE1OfTheEulerFamilyIsMeasured) {
    for (IntegratorKind k : {IntegratorKind::euler, IntegratorKind::symplectic}) {
        const EnergyChange c = energy_over_phases(k);
        std::printf("split %s, e = 1, 16 phases: energy change %.3g ... %.3g\n", to_string(k), c.min, c.max);
        EXPECT_TRUE(std::isfinite(c.min) && std::isfinite(c.max));
    }
}

// Zeno: dropped from 10 m onto e = 0.6 at dt = 0.01 s, the bounces end (the rest rule,
// kRestSpeed) at t1 (1 + e)/(1 - e), t1 = sqrt(2 h/g); the reference's own rule ends
// them early by < 2 kRestSpeed/(g (1 - e)) = 5.1e-5 s.
TEST(SplitContacts, ZenoRestTime) {
    constexpr double h = 10.0, e = 0.6, dt = 0.01;
    const double zeno = std::sqrt(2.0 * h / g) * (1.0 + e) / (1.0 - e);
    for (IntegratorKind k : {IntegratorKind::heun, IntegratorKind::rk4}) {
        const Plan<double> p = compile_plan<double>(ground_scene(k, dt, e, h, 0.0, 7.0));
        const World<double> w = test::advance(p, 700, true);
        ASSERT_FALSE(w.events.empty());
        const ImpactEvent& last = w.events.back();
        EXPECT_EQ(last.vn_out, 0.0) << to_string(k);
        EXPECT_NEAR(last.t, zeno, 1e-3) << to_string(k);
        EXPECT_EQ(w.state.y[0], Yc);  // resting on the contact line ever since
        EXPECT_EQ(w.state.vy[0], 0.0);
    }
}

// e = 0.99 at dt = 0.1 s: near the end hundreds of bounces fall into one step. The cascade
// is cut at kMaxSplitContacts per step and the particle rests; the run ends.
TEST(SplitContacts, ZenoCascadeInsideOneStepEnds) {
    const Plan<double> p = compile_plan<double>(ground_scene(IntegratorKind::heun, 0.1, 0.99, 1.0, 0.0, 200.0));
    const World<double> w = test::advance(p, 2000, true);
    int worst = 0, run = 0;
    long long step_of_run = -1;
    for (const ImpactEvent& ev : w.events) {
        const long long n = static_cast<long long>(std::floor(ev.t / 0.1));
        run = n == step_of_run ? run + 1 : 1;
        step_of_run = n;
        worst = std::max(worst, run);
    }
    EXPECT_LE(worst, kMaxSplitContacts);
    EXPECT_EQ(w.state.y[0], Yc);
    EXPECT_EQ(w.state.vy[0], 0.0);
}

// Obstacle at c, radius R, reach rho = R + r, mass M; the particle comes in along -x at
// speed 5 m/s with impact parameter b, no forces. Contact where |p - c| = rho, at
// x = cx + sqrt(rho² - b²); n = (sqrt(rho² - b²), b)/rho; the rebound is
// v' = v + n J/m with J = -(v·n)(1 + e)/(1/m + 1/M).
struct Hit {
    double b, M;
};

class SplitObstacle : public ::testing::TestWithParam<IntegratorKind> {};

TEST_P(SplitObstacle, HeadOnAndGlancingReboundsInClosedForm) {
    constexpr double cx = 500.0, cy = 300.0, R = 20.0, e = 0.6, speed = 5.0, dt = 0.1, x0 = 540.0;
    const double rho = R + r;
    for (const Hit hit : {Hit{0.0, INFINITY}, Hit{12.0, 100.0}, Hit{19.0, INFINITY}}) {
        Scene s = one_particle({x0, cy + hit.b}, {-speed, 0.0}, dt, 10.0);
        s.run.integrator = GetParam();
        s.run.collisions = CollisionMode::split;
        s.run.response = ResponseMode::impulse;
        ObstacleDef o;
        o.center = {cx, cy};
        o.radius = R;
        o.mass = hit.M;
        o.restitution = e;
        s.obstacle.push_back(o);
        const Plan<double> p = compile_plan<double>(s);
        const World<double> w = test::advance(p, 100, true);
        const double a = std::sqrt(rho * rho - hit.b * hit.b);
        const double nx = a / rho, ny = hit.b / rho;
        const double vn = -speed * nx;
        const double J = -vn * (1.0 + e) / (1.0 + 1.0 / hit.M);
        const double vx = -speed + nx * J, vy = ny * J;
        ASSERT_EQ(w.events.size(), 1u) << hit.b;
        EXPECT_NEAR(w.events[0].t, (x0 - cx - a) / speed, 1e-10) << hit.b;
        EXPECT_NEAR(w.events[0].vn_in, vn, 1e-10) << hit.b;
        EXPECT_NEAR(std::hypot(w.state.vx[0], w.state.vy[0]), std::hypot(vx, vy), 1e-10) << hit.b;
        EXPECT_NEAR(std::atan2(w.state.vy[0], w.state.vx[0]), std::atan2(vy, vx), 1e-10) << hit.b;
        // Where the rest of the run took it: from the contact point at the rebound velocity.
        const double t_hit = (x0 - cx - a) / speed, t = 10.0;
        EXPECT_NEAR(w.state.x[0], cx + a + vx * (t - t_hit), 1e-9) << hit.b;
        EXPECT_NEAR(w.state.y[0], cy + hit.b + vy * (t - t_hit), 1e-9) << hit.b;
    }
}

INSTANTIATE_TEST_SUITE_P(Integrators, SplitObstacle,
                         ::testing::Values(IntegratorKind::euler, IntegratorKind::symplectic, IntegratorKind::heun,
                                           IntegratorKind::rk4),
                         [](const auto& info) { return std::string(to_string(info.param)); });

// The first entry of a polynomial gap: a quadratic with a double root and a quartic whose
// first entry comes after an excursion that stays positive.
TEST(FirstEntry, FindsTheEarliestCrossingToAdjacentDoubles) {
    const double quad[3] = {1.0, -2.0, 1.0};  // (s - 1)²: touches at 1, never below
    const PolyEntry none = first_entry(quad, 2, 3.0);
    EXPECT_TRUE(!none.found || std::fabs(none.time - 1.0) < 1e-7);
    // (s - 0.5)(s - 2)(s - 3)(s - 4) > 0 on [0, 0.5): the first entry is 0.5.
    const double c[5] = {12.0, -37.0, 30.5, -9.5, 1.0};
    const PolyEntry e = first_entry(c, 4, 5.0);
    ASSERT_TRUE(e.found);
    EXPECT_NEAR(e.time, 0.5, 1e-15);
    EXPECT_LE(poly_eval(c, 4, e.time), 0.0);
    EXPECT_GT(poly_eval(c, 4, std::nextafter(e.time, 0.0)), 0.0);
}

}  // namespace
}  // namespace eulerlab
