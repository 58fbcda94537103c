// The tuning logic that needs no simulation: how a sweep's candidates are read at a
// tolerance (largest confirmed pass, what limited it, the cheapest recommendation), and
// that tuning on the first particles keeps the scene's layout.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/plan.h"
#include "sim/run.h"
#include "sim/scene_toml.h"
#include "studies/timestep_budget.h"
#include "studies/work_cost.h"
#include "studies/tune.h"

namespace eulerlab {
namespace {

TuneCandidate cand(double dt, double err, double cost, bool stable = true, bool tunnel_safe = true) {
    TuneCandidate c;
    c.dt = dt;
    c.divisor = int(std::lround(0.1 / dt));
    c.max_position_error = stable ? err : std::numeric_limits<double>::infinity();
    c.rms_position_error = c.max_position_error / 3.0;
    c.cost = cost;
    c.stable = stable;
    c.tunnel_safe = tunnel_safe;
    return c;
}

TuneConfig config(IntegratorKind k, std::vector<TuneCandidate> cs, TuneStop stop = TuneStop::passed) {
    TuneConfig c;
    c.integrator = k;
    c.response = k == IntegratorKind::book ? ResponseMode::force : ResponseMode::impulse;
    c.candidates = std::move(cs);
    c.stop = stop;
    return c;
}

TuneSweep sweep_of(std::vector<TuneConfig> configs) {
    TuneSweep s;
    s.scene = "test";
    s.particles = s.particles_in_scene = 1;
    s.spacing = 0.1;
    s.t_end = 1.0;
    s.scalars = {ScalarKind::f64};
    s.confirm = true;
    s.max_cost_factor = 10.0;
    s.plateau_ratio = 0.5;
    s.plateau_span = 20.0;
    s.reference_cost = 1e-5;
    s.configs = std::move(configs);
    return s;
}

TEST(Tune, LargestConfirmedPassAndWhatLimitedIt) {
    // 0.1 fails on accuracy, 0.05 passes but 0.02 does not (a lucky dt), 0.01 and 0.005 pass.
    const TuneSweep s = sweep_of({config(IntegratorKind::symplectic,
                                         {cand(0.1, 5.0, 1e-6), cand(0.05, 0.5, 2e-6), cand(0.02, 2.0, 5e-6),
                                          cand(0.01, 0.8, 1e-5), cand(0.005, 0.4, 2e-5)})});
    const TuneResult r = evaluate_sweep(s, 1.0);
    ASSERT_EQ(r.rows.size(), 1u);
    ASSERT_TRUE(r.rows[0].passing.has_value());
    EXPECT_EQ(*r.rows[0].passing, 3u);  // 0.01: confirmed by 0.005; 0.05 is not confirmed by 0.02
    EXPECT_EQ(r.rows[0].limited_by, "accuracy");
    ASSERT_TRUE(r.recommended.has_value());
    EXPECT_NE(r.summary.find("dt = 0.01 s"), std::string::npos) << r.summary;
}

TEST(Tune, LargestCandidateThatPassesIsLimitedByTheOutputSpacing) {
    const TuneSweep s = sweep_of({config(IntegratorKind::rk4, {cand(0.1, 0.1, 1e-6), cand(0.05, 0.1, 2e-6)})});
    const TuneResult r = evaluate_sweep(s, 1.0);
    ASSERT_TRUE(r.rows[0].passing.has_value());
    EXPECT_EQ(*r.rows[0].passing, 0u);
    EXPECT_EQ(r.rows[0].limited_by, "output spacing");
}

TEST(Tune, StabilityAndTunnellingAreNamed) {
    const TuneSweep s = sweep_of({config(IntegratorKind::euler, {cand(0.1, 0.0, 1e-6, false), cand(0.05, 0.1, 2e-6),
                                                                 cand(0.02, 0.1, 4e-6)}),
                                  config(IntegratorKind::heun, {cand(0.1, 0.1, 1e-6, true, false),
                                                                cand(0.05, 0.1, 2e-6), cand(0.02, 0.1, 4e-6)})});
    const TuneResult r = evaluate_sweep(s, 1.0);
    EXPECT_EQ(r.rows[0].limited_by, "stability");
    EXPECT_EQ(r.rows[1].limited_by, "tunnelling");
}

TEST(Tune, RecommendsTheCheapestPassAndComparesWithTheBook) {
    const TuneSweep s = sweep_of({config(IntegratorKind::book, {cand(0.1, 9.0, 1e-6), cand(0.05, 0.9, 8e-6),
                                                                cand(0.02, 0.9, 2e-5)}),
                                  config(IntegratorKind::implicit, {cand(0.1, 0.5, 2e-6), cand(0.05, 0.5, 4e-6)})});
    const TuneResult r = evaluate_sweep(s, 1.0);
    ASSERT_TRUE(r.recommended.has_value());
    EXPECT_EQ(*r.recommended, 1u);
    EXPECT_NE(r.summary.find("4x cheaper than the book"), std::string::npos) << r.summary;
    const nlohmann::json j = to_json(r);
    EXPECT_DOUBLE_EQ(j["speedup_vs_book"].get<double>(), 4.0);
    EXPECT_EQ(j["recommendation"]["integrator"], "implicit");
}

TEST(Tune, NothingPassesSaysSoWithTheBest) {
    const TuneSweep s = sweep_of({config(IntegratorKind::symplectic, {cand(0.1, 30.0, 1e-6), cand(0.05, 20.0, 2e-6)},
                                         TuneStop::plateau)});
    const TuneResult r = evaluate_sweep(s, 1.0);
    EXPECT_FALSE(r.recommended.has_value());
    EXPECT_EQ(r.summary.rfind("no configuration passes at 1 m", 0), 0u) << r.summary;
    EXPECT_NE(r.summary.find("the smallest error measured is 20 m, by symplectic at dt = 0.05 s"), std::string::npos)
        << r.summary;
    EXPECT_NE(r.summary.find("it fails on accuracy"), std::string::npos) << r.summary;
    EXPECT_EQ(r.rows[0].limited_by, "none: error floor from dt = 0.05 s");
    EXPECT_TRUE(to_json(r)["recommendation"].is_null());
}

// The best error can be within the tolerance and still not pass (here: not confirmed by
// the next smaller dt, which is over the work budget): the summary says why, and never
// that nothing meets a tolerance the best error meets.
TEST(Tune, ABestWithinTheToleranceSaysWhyItDoesNotPass) {
    TuneCandidate over = cand(0.05, 0.0, 1e-5);
    over.abandoned = true;
    over.max_position_error = std::numeric_limits<double>::infinity();
    const TuneSweep s = sweep_of({config(IntegratorKind::symplectic, {cand(0.1, 0.0869, 1e-6), over}, TuneStop::cost)});
    const TuneResult r = evaluate_sweep(s, 0.1);
    EXPECT_FALSE(r.recommended.has_value());
    EXPECT_EQ(r.summary.find("meets"), std::string::npos) << r.summary;
    EXPECT_NE(r.summary.find("0.0869 m"), std::string::npos) << r.summary;
    EXPECT_NE(r.summary.find("not confirmed: the next smaller dt, 0.05 s, fails on work budget"), std::string::npos)
        << r.summary;
}

TEST(Tune, TheSmallestCandidatePassesAlone) {
    TuneCandidate last = cand(0.01, 0.5, 1e-5);
    last.smallest = true;
    const TuneSweep s = sweep_of({config(IntegratorKind::rk4, {cand(0.1, 5.0, 1e-6), last})});
    const TuneResult r = evaluate_sweep(s, 1.0);
    ASSERT_TRUE(r.rows[0].passing.has_value());
    EXPECT_EQ(*r.rows[0].passing, 1u);
    EXPECT_NE(r.summary.find("no smaller one confirms it"), std::string::npos) << r.summary;
}

TEST(Tune, FirstParticlesKeepTheLayout) {
    Scene s;
    ParticleGroupDef g;
    g.count = 50;
    s.particles = g;
    s.obstacles = ObstacleGroupDef{};
    const Plan<double> all = compile_plan<double>(s);
    const Plan<double> first = compile_plan<double>(with_first_particles(s, 7));
    ASSERT_EQ(first.particle_count(), 7u);
    for (std::size_t i = 0; i < 7; ++i) {
        EXPECT_EQ(first.initial.x[i], all.initial.x[i]);
        EXPECT_EQ(first.initial.y[i], all.initial.y[i]);
    }
    ASSERT_EQ(first.obstacles.size(), all.obstacles.size());
    for (std::size_t k = 0; k < all.obstacles.size(); ++k) {
        EXPECT_EQ(first.obstacles.cx[k], all.obstacles.cx[k]);
        EXPECT_EQ(first.obstacles.cy[k], all.obstacles.cy[k]);
        EXPECT_EQ(first.obstacles.tolerance[k], all.obstacles.tolerance[k]);
    }
}

// Counted work: per particle and step, the integrator's force evaluations and one test
// per contact surface; the substep integrator counts inner steps of the world, adaptive
// inner steps of each particle.
TEST(TuneWork, CountsOfARun) {
    const RunWork rk4 = run_work(IntegratorKind::rk4, CollisionMode::swept, 3, 2, 10, 0);
    EXPECT_EQ(rk4.particle_steps, 30.0);
    EXPECT_EQ(rk4.rhs_evals, 120.0);
    EXPECT_EQ(rk4.contact_tests, 60.0);
    EXPECT_EQ(run_work(IntegratorKind::substep, CollisionMode::discrete, 3, 1, 10, 70).particle_steps, 210.0);
    EXPECT_EQ(run_work(IntegratorKind::adaptive, CollisionMode::discrete, 3, 1, 10, 70).particle_steps, 70.0);
    // The priced work: weights times counts (work_cost.h).
    using namespace cost_model;
    EXPECT_DOUBLE_EQ(work_units(rk4), 30.0 * particle_step + 120.0 * rhs_eval + 60.0 * swept_test);
    ReferenceStats st;
    st.steps = 5;
    st.rhs_evals = 7;
    st.root_evals = 11;
    EXPECT_DOUBLE_EQ(work_units(st), 5.0 * reference_step + 7.0 * reference_rhs +
                                         11.0 * reference_root);
}

// The in-run bound: keep_going is asked after every outer step and stops the run there.
TEST(TuneWork, KeepGoingStopsTheRunAtTheStepItSays) {
    const Scene scene = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/drop-obstacle.toml");
    Scene s = scene;
    s.run.integrator = IntegratorKind::adaptive;
    RunOptions ro;
    ro.steps_per_sample = 1000000;  // one sample block: the bound must hold inside it
    long long asked = 0;
    ro.keep_going = [&](long long steps, long long) {
        ++asked;
        return steps < 7;
    };
    const RunOutcome r = run_simulation<double>(compile_plan<double>(s), ro, [](double, const State<double>&) {});
    EXPECT_TRUE(r.stopped);
    EXPECT_EQ(r.steps, 7);
    EXPECT_EQ(asked, 7);
}

// Decisions on counted work come out the same every time: two sweeps of a small scene
// with a budget that abandons some candidates agree on everything but measured CPU.
TEST(TuneWork, TheWorkBudgetIsDeterministic) {
    const Scene scene = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/drop-obstacle.toml");
    TuneOptions opt;
    opt.integrators = {IntegratorKind::symplectic, IntegratorKind::rk4, IntegratorKind::adaptive};
    opt.split = false;
    opt.whole_ladder = true;
    opt.max_cost_factor = 2.0;
    opt.repetitions = 1;
    const TuneSweep a = sweep_scene(scene, {1.0}, opt), b = sweep_scene(scene, {1.0}, opt);
    ASSERT_EQ(a.configs.size(), b.configs.size());
    int abandoned = 0;
    for (std::size_t i = 0; i < a.configs.size(); ++i) {
        ASSERT_EQ(a.configs[i].candidates.size(), b.configs[i].candidates.size());
        for (std::size_t j = 0; j < a.configs[i].candidates.size(); ++j) {
            const TuneCandidate &x = a.configs[i].candidates[j], &y = b.configs[i].candidates[j];
            EXPECT_EQ(x.abandoned, y.abandoned);
            EXPECT_EQ(x.cost, y.cost);
            EXPECT_EQ(x.t_reached, y.t_reached);
            EXPECT_EQ(x.max_position_error, y.max_position_error);
            abandoned += x.abandoned;
        }
    }
    EXPECT_GT(abandoned, 0) << "the budget should stop the smallest dt";
    EXPECT_EQ(to_json(evaluate_sweep(a, 1.0))["summary"], to_json(evaluate_sweep(b, 1.0))["summary"]);
}

// The budget's stability column against its closed form: explicit stages under drag k|q|q/m
// are stable while dt·2k·q/m is within the real stability interval (2; rk4 2.7853), at
// the speed q = v_max + |wind| relative to the air, for the smallest m/k of the scene.
TEST(TimestepBudget, StabilityColumnIsTheDragLimitAtVmax) {
    // RK4's interval: R(z) = 1 + z + z²/2 + z³/6 + z⁴/24 returns to 1 at z = -2.7853.
    const double z = -stability_interval(IntegratorKind::rk4);
    EXPECT_NEAR(1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0, 1.0, 1e-12);
    Scene s;
    s.drag = DragDef{};
    s.particle.push_back({{500.0, 500.0}, {0.0, 0.0}, 2.0, 0.1});
    s.particle.push_back({{510.0, 500.0}, {0.0, 0.0}, 1.0, 0.2});  // the smallest m/k
    const double k = 0.5 * 1.23 * M_PI * 0.2 * 0.2 * 0.6;
    const double v = 30.0;
    const Plan<double> plan = compile_plan<double>(s);
    EXPECT_NEAR(stability_dt(plan, IntegratorKind::symplectic, v), 1.0 / (k * v), 1e-12);
    EXPECT_NEAR(stability_dt(plan, IntegratorKind::book, v), 1.0 / (k * v), 1e-12);
    EXPECT_NEAR(stability_dt(plan, IntegratorKind::heun, v), 1.0 / (k * v), 1e-12);
    EXPECT_NEAR(stability_dt(plan, IntegratorKind::rk4, v), 2.785293563405282 / (2.0 * k * v), 1e-12);
    EXPECT_TRUE(std::isinf(stability_dt(plan, IntegratorKind::implicit, v)));
    EXPECT_TRUE(std::isinf(stability_dt(plan, IntegratorKind::substep, v)));
    // A relative wind adds its speed to the speed against the air.
    s.wind = WindDef{};
    s.wind->model = WindModel::relative;
    s.wind->speed = 10.0;
    EXPECT_NEAR(stability_dt(compile_plan<double>(s), IntegratorKind::euler, v), 1.0 / (k * (v + 10.0)), 1e-12);
    // Without drag: no limit.
    s.drag.reset();
    s.wind.reset();
    EXPECT_TRUE(std::isinf(stability_dt(compile_plan<double>(s), IntegratorKind::euler, v)));
}

// The tunnelling column against its closed form: with tol = 0 a uniform beam misses 1 %
// at v·dt = 0.2438 (R + r) (studies/study_geometry.h), so dt = 0.2438 (R + r)/v_max;
// no limit for swept collisions. The accuracy column: (tol/C)^(1/p) of an exact power law.
TEST(TimestepBudget, TunnellingColumnAndAccuracyFit) {
    const Scene scene = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/drop-obstacle.toml");
    TuneOptions opt;
    opt.integrators = {IntegratorKind::symplectic};
    opt.split = false;
    opt.divisors = {1, 2};
    opt.pilot_divisors = {1, 2};
    const TuneSweep sw = sweep_scene(scene, {1.0}, opt);
    ASSERT_EQ(sw.budget.lines.size(), 2u);
    const BudgetLine& discrete = sw.budget.lines[0];
    const BudgetLine& swept = sw.budget.lines[1];
    ASSERT_EQ(swept.collisions, CollisionMode::swept);
    // rho with a missed share of 1 %, by bisection on a midpoint-rule integral (not the
    // geometry code's own evaluation).
    auto missed = [](double rho) {
        const int n = 200000;
        double sum = 0.0;
        for (int i = 0; i < n; ++i) {
            const double beta = (i + 0.5) / n;
            sum += std::max(0.0, 1.0 - std::sqrt(1.0 - beta * beta) / rho);
        }
        return sum / n;
    };
    double lo = 0.1, hi = 1.0;
    for (int i = 0; i < 50; ++i) (missed(0.5 * (lo + hi)) > 0.01 ? hi : lo) = 0.5 * (lo + hi);
    EXPECT_NEAR(lo, 0.2438, 1e-4);
    const double reach = 20.0 + 0.1;  // R + r
    EXPECT_NEAR(discrete.tunnelling, lo * reach / sw.max_speed, 1e-5 * discrete.tunnelling);
    EXPECT_TRUE(std::isinf(swept.tunnelling));
    EXPECT_TRUE(std::isinf(discrete.stability));  // the scene has no drag

    const AccuracyFit f = fit_accuracy({{0.1, 3.0 * 0.01}, {0.05, 3.0 * 0.0025}, {0.02, 3.0 * 0.0004}});
    EXPECT_TRUE(f.converges);
    EXPECT_NEAR(f.p, 2.0, 1e-12);
    EXPECT_NEAR(f.c, 3.0, 1e-11);
    EXPECT_NEAR(accuracy_dt(f, 0.03), 0.1, 1e-12);
    const BudgetLine l = budget_line(IntegratorKind::rk4, CollisionMode::discrete, ScalarKind::f64, 0.5, 0.05,
                                     {{0.1, 0.03}, {0.05, 0.0075}}, {1.0, 0.0003});
    EXPECT_EQ(l.limit[0], "tunnelling");  // accuracy allows 0.577 s
    EXPECT_NEAR(l.smallest[1], 0.01, 1e-12);
    EXPECT_EQ(l.limit[1], "accuracy");
    // No convergence: unknown.
    EXPECT_FALSE(fit_accuracy({{0.1, 5.0}, {0.05, 5.0}}).converges);
    // A slope of 0.3 (error at a floor) is not convergence either: half the lowest order.
    EXPECT_FALSE(fit_accuracy({{0.1, 1.0}, {0.01, std::pow(10.0, -0.3)}}).converges);
    EXPECT_TRUE(fit_accuracy({{0.1, 1.0}, {0.01, std::pow(10.0, -0.6)}}).converges);
}

}  // namespace
}  // namespace eulerlab
