// The tuning logic that needs no simulation: how a sweep's candidates are read at a
// tolerance (largest confirmed pass, what limited it, the cheapest recommendation), and
// that tuning on the first particles keeps the scene's layout.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/plan.h"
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
    EXPECT_EQ(r.summary.rfind("no configuration meets 1 m; the best is symplectic at dt = 0.05 s", 0), 0u)
        << r.summary;
    EXPECT_EQ(r.rows[0].limited_by, "none: error floor from dt = 0.05 s");
    EXPECT_TRUE(to_json(r)["recommendation"].is_null());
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

}  // namespace
}  // namespace eulerlab
