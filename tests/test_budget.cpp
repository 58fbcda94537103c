// The error budget (studies/budget.h): the per-particle figures on trajectories made by
// hand, and the table on a small book-code scene against one reference trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "reference/compare.h"
#include "reference/reference.h"
#include "sim/plan.h"
#include "sim/scene_toml.h"
#include "studies/budget.h"
#include "studies/comparison.h"

namespace eulerlab {
namespace {

State<double> state(std::vector<double> x, std::vector<double> y) {
    State<double> s;
    s.resize(x.size());
    s.x = std::move(x);
    s.y = std::move(y);
    return s;
}

// Particle 0 drifts away (0, 0.5, 2 m), particle 1 crosses the wrapping edge in one run
// only (x = 9.9 against 0.1 in a 10 m world: 0.2 m apart, not 9.8 m).
TEST(Budget, ParticleErrorsAreWrapAwareAndGiveTheFirstExceedance) {
    Trajectory a, b;
    a.t = b.t = {0.0, 1.0, 2.0};
    a.samples = {state({0, 5}, {0, 0}), state({0.5, 9.9}, {0, 0}), state({2, 9.9}, {0, 0})};
    b.samples = {state({0, 5}, {0, 0}), state({0, 0.1}, {0, 0}), state({0, 0.1}, {0, 0})};
    WorldDef w;
    w.width = 10.0;
    w.wrap_x = true;
    const ParticleErrors pe = particle_errors(a, b, w, 1.0);
    ASSERT_EQ(pe.max_error.size(), 2u);
    EXPECT_DOUBLE_EQ(pe.max_error[0], 2.0);
    EXPECT_NEAR(pe.max_error[1], 0.2, 1e-12);
    EXPECT_EQ(pe.first_exceed[0], 2.0);
    EXPECT_EQ(pe.first_exceed[1], 2.0);  // never: counted as t_end
}

// An error below 10x the reference's own error estimate is not a number in the JSON.
TEST(Budget, ErrorsTheReferenceCannotResolveAreNull) {
    ErrorBudget b;
    b.reference_error = 0.05;
    BudgetRow r;
    r.name = "baseline";
    r.max_error = 2.0;
    r.median_error = 0.5;  // exactly 10x: resolved
    r.p90_error = 0.4999;
    b.rows.push_back(r);
    const nlohmann::json j = budget_json(b);
    EXPECT_EQ(j[0]["max_error"], 2.0);
    EXPECT_EQ(j[0]["median_error"], 0.5);
    EXPECT_TRUE(j[0]["p90_error"].is_null());
}

// Book-code, 20 particles, 30 s, against one CVODE trajectory. Until a particle's first
// contact only the free fall differs between the rows: semi-implicit Euler runs ahead of
// the fall by about (dt/2)|v|, which passes 1 m at about 2 s (|v| ~ 19 m/s) at dt = 0.1 s.
TEST(Budget, BookCodeTableAgainstOneReference) {
    const Scene scene = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/book-code.toml",
                                        {"particles.count=20"});
    const Plan<double> plan = compile_plan<double>(scene);
    const ReferenceResult ref = integrate_reference(plan, run_sample_times(scene, 1), ReferenceOptions{});
    const ErrorBudget b = error_budget(scene, 1, ref.trajectory);
    ASSERT_EQ(b.rows.size(), 6u);
    const char* names[] = {"baseline", "impulse", "keep_loads", "double", "swept", "fine_dt"};
    for (std::size_t k = 0; k < 6; ++k) {
        EXPECT_EQ(b.rows[k].name, names[k]);
        EXPECT_FALSE(b.rows[k].unstable) << names[k];
        std::printf("[measured] budget %-10s max %8.4g median %8.4g p90 %8.4g horizon %5.3g removed %6.3f %6.3f\n",
                    names[k], b.rows[k].max_error, b.rows[k].median_error, b.rows[k].p90_error,
                    b.rows[k].horizon_median, b.rows[k].removed_median, b.rows[k].removed_max);
    }
    const BudgetRow& base = b.rows[0];
    EXPECT_EQ(base.removed_median, 0.0);

    // Each row is its own run measured against the same reference: the fine-dt row, which
    // samples every 100 of its steps, gives compare_trajectories' maximum on its own run.
    Scene fine = scene;
    fine.run.dt /= 100.0;
    Trajectory tr;
    simulate_scene(fine, 100, tr);
    EXPECT_EQ(b.rows[5].max_error, compare_trajectories(tr, ref.trajectory, scene.world).max_position_error);
    EXPECT_NEAR(b.rows[5].removed_median, 1.0 - b.rows[5].median_error / base.median_error, 1e-15);

    EXPECT_GE(base.horizon_median, 2.0);   // measured 2.1 s
    EXPECT_LE(base.horizon_median, 2.3);
    EXPECT_GT(b.rows[5].horizon_median, 4.0 * base.horizon_median);  // measured 28.1 s against 2.1 s
    EXPECT_GT(b.rows[5].removed_median, 0.5);                        // measured 0.79
}

}  // namespace
}  // namespace eulerlab
