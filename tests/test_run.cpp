// Determinism, and the unstable-run path.
#include <gtest/gtest.h>

#include <stdexcept>

#include "sim/run.h"
#include "sim/step.h"
#include "sim/scene_toml.h"
#include "sim/stability.h"
#include "tests/sim_fixtures.h"

namespace eulerlab {
namespace {

Trajectory run_to_trajectory(const Scene& s, RunOutcome* outcome = nullptr) {
    Trajectory tr;
    const Plan<float> plan = compile_plan<float>(s);
    RunOutcome r = run_simulation<float>(plan, RunOptions{10, true}, collect_into<float>(tr));
    if (outcome) *outcome = r;
    return tr;
}

TEST(Run, SameSceneAndSeedGiveTheSameNumbers) {
    Scene s = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/book-text.toml");
    s.run.t_end = 5.0;
    RunOutcome ra, rb;
    const Trajectory a = run_to_trajectory(s, &ra), b = run_to_trajectory(s, &rb);
    ASSERT_EQ(a.samples.size(), 6u);  // t = 0, 1, ..., 5
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
        EXPECT_EQ(a.samples[k].x, b.samples[k].x);
        EXPECT_EQ(a.samples[k].vy, b.samples[k].vy);
    }
    ASSERT_EQ(ra.events.size(), rb.events.size());
    s.run.seed = 2;
    const Trajectory c = run_to_trajectory(s);
    EXPECT_NE(a.samples[0].x, c.samples[0].x);  // the seed does place the particles
}

TEST(Run, SamplesAtTheStatedTimes) {
    Scene s = test::one_particle({0, 0}, {1, 0}, 0.1, 1.0);
    const Plan<double> plan = compile_plan<double>(s);
    Trajectory tr;
    run_simulation<double>(plan, RunOptions{3, false}, collect_into<double>(tr));
    // every 3 steps, and the last sample at t_end
    ASSERT_EQ(tr.t.size(), 5u);
    EXPECT_DOUBLE_EQ(tr.t[1], 0.3);
    EXPECT_DOUBLE_EQ(tr.t.back(), 1.0);
    EXPECT_EQ(step_count(30.0, 0.1).value_or(0), 300);
    EXPECT_FALSE(step_count(1.0, 0.3).has_value());
}

// Smoke (1 g, r = 5 cm) in the book's 10 m/s wind at the book's dt: drag balances the
// wind force at 10 m/s, where explicit drag needs dt < m/(k v) = 0.0345 s. The book's
// scheme must blow up and the run must say who, when and why; the stable options must
// stay finite and bounded over the same run.
Scene smoke_in_wind(IntegratorKind k) {
    Scene s = test::one_particle({100, 500}, {0, 0}, 0.1, 20.0);
    s.particle[0].mass = 0.001;
    s.particle[0].radius = 0.05;
    s.gravity = GravityDef{};
    s.drag = DragDef{};
    s.wind = WindDef{};
    s.run.integrator = k;
    return s;
}

TEST(Run, SmokeInWindIsUnstableWithTheBookScheme) {
    const Plan<float> plan = compile_plan<float>(smoke_in_wind(IntegratorKind::book));
    const RunOutcome r = run_simulation<float>(plan, RunOptions{}, [](double, const State<float>&) {});
    ASSERT_TRUE(r.instability.has_value());
    EXPECT_EQ(r.instability->id, 0u);
    EXPECT_LT(r.instability->t, 20.0);
    EXPECT_NE(r.instability->cause.find("drag stability limit"), std::string::npos) << r.instability->cause;
}

TEST(Run, SmokeInWindStaysBoundedWithTheStableOptions) {
    for (IntegratorKind k : {IntegratorKind::implicit, IntegratorKind::substep}) {
        const Plan<float> plan = compile_plan<float>(smoke_in_wind(k));
        double max_speed = 0.0;
        const RunOutcome r = run_simulation<float>(plan, RunOptions{}, [&](double, const State<float>& s) {
            max_speed = std::max(max_speed, double(std::hypot(s.vx[0], s.vy[0])));
        });
        EXPECT_FALSE(r.instability.has_value()) << to_string(k);
        // Equilibrium: drag on |v| balances weight and wind: |v| = sqrt(|F|/k) = 10.0 m/s.
        EXPECT_LT(max_speed, 10.5) << to_string(k);
        EXPECT_GT(max_speed, 9.5) << to_string(k);
    }
}

// A tolerance nothing can meet (below rounding; the loader refuses it in a file) used to
// shrink the step without bound and never finish one step: now every step stays at or
// above h_min and the run stops at the substep budget, naming the particle and why.
TEST(Run, AdaptiveRunStopsAtItsSubstepBudget) {
    Scene s = smoke_in_wind(IntegratorKind::adaptive);
    s.run.scalar = ScalarKind::f64;
    s.run.adaptive_tolerance = 1e-300;
    const Plan<double> plan = compile_plan<double>(s);
    const RunOutcome r = run_simulation<double>(plan, RunOptions{}, [](double, const State<double>&) {});
    ASSERT_TRUE(r.instability.has_value());
    EXPECT_EQ(r.instability->id, 0u);
    EXPECT_NE(r.instability->cause.find("adaptive integrator used more than"), std::string::npos) << r.instability->cause;
    EXPECT_LE(r.substeps, 3 * adaptive_trials_per_step + 3);
}

// The step count is bounded (scene_limits.h) and never overflows: 1e18 steps is no count.
TEST(Run, StepCountHasALimit) {
    EXPECT_EQ(step_count(1e9, 1.0).value_or(0), 1000000000);
    EXPECT_FALSE(step_count(1e9 + 1, 1.0).has_value());
    EXPECT_FALSE(step_count(1e300, 1e-10).has_value());
    EXPECT_FALSE(step_count(30.0, 1e-300).has_value());
    Scene s = test::one_particle({0, 0}, {1, 0}, 0.1, 1.0);
    s.run.t_end = 1e300;
    const Plan<double> plan = compile_plan<double>(s);
    EXPECT_THROW(run_simulation<double>(plan, RunOptions{}, [](double, const State<double>&) {}), std::invalid_argument);
}

}  // namespace
}  // namespace eulerlab
