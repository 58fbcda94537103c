// The reference solvers against each other on a full scene, the statistics across
// re-initialisations, failures that must stop the run, determinism, the comparison
// helpers and the error estimate.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "reference/compare.h"
#include "reference/reference.h"
#include "test_reference_scenes.h"

namespace eulerlab {
namespace {

using testing::bare_scene;
using testing::book_text_scene;
using testing::obstacle_at;
using testing::options_for;
using testing::particle_at;

// Drag, book wind, ground, obstacles, wrap: the book-text scene with 40 particles for
// 30 s, every particle falling onto obstacles and the ground, coming to rest, sliding
// under the wind. The solvers must agree far below 1e-6 m.
// Measured max position error CVODE (Adams) vs GSL (rk8pd), both at atol 1e-12:
//   rtol 1e-10: 4.5e-5 m;  rtol 1e-12: 1.1e-6 m;  rtol 1e-13: 8.0e-8 m;  rtol 1e-14: 2.8e-8 m.
// At 1e-12 the worst particle is one with 9 obstacle impacts: each convex impact
// multiplies a position error by 2-5 (the outgoing direction turns by 2 dp / rho), so
// CVODE's ~1e-12 relative error grows to 1e-6 m. At 1e-13 and below the worst is a
// particle whose last tiny bounce rebounds at 1.00015e-4 m/s in CVODE and just below
// rest_speed = 1e-4 m/s in GSL: one more bounce of 5e-10 m in one run (and 25 vs 24
// ground events), which changes its later drag by (vy/vx)² ~ 1e-8 (4e-8 m at t = 30 s).
// Test at rtol 1e-13: threshold 2e-7 m (measured 8.0e-8 m).
TEST(ReferenceCrossCheck, CvodeAgreesWithGslOnTheBookScene) {
    const Plan<double> plan = compile_plan<double>(book_text_scene(40));
    const std::vector<double> t = uniform_sample_times(30.0, 0.1);
    const ReferenceResult cv = integrate_reference(plan, t, options_for(ReferenceSolver::cvode_adams, 1e-13, 1e-12));
    const ReferenceResult gs = integrate_reference(plan, t, options_for(ReferenceSolver::gsl_rk8pd, 1e-13, 1e-12));
    const TrajectoryError e = compare_trajectories(cv.trajectory, gs.trajectory, plan.world);
    const EventMatch m = match_events(cv.trajectory, gs.trajectory, plan.particle_count());
    std::printf("[measured] cvode vs gsl, book scene, rtol 1e-13: max %.3e m, rms %.3e m, final %.3e m, "
                "velocity %.3e m/s; impacts %zu / %zu, wraps %zu / %zu, first impact time max %.3e s\n",
                e.max_position_error, e.rms_position_error, e.final_position_error, e.max_velocity_error, m.impacts_a,
                m.impacts_b, m.wraps_a, m.wraps_b, m.first_impact_time_error_max);
    // Margins are smaller than 10x here: the figures are set by one chaotic particle and
    // one threshold case, and are reproducible (the computation is deterministic).
    EXPECT_LT(e.max_position_error, 2e-7);            // measured 8.0e-8 m
    EXPECT_LT(e.rms_position_error, 2e-8);            // measured 6.3e-9 m
    EXPECT_EQ(m.particles_unmatched, 0u);
    EXPECT_EQ(m.first_target_mismatches, 0u);
    EXPECT_LT(m.first_impact_time_error_max, 5e-11);  // measured 4.1e-12 s
    // Impact counts differ only by the threshold cases (measured: 3 of 1115).
    EXPECT_LE(std::max(m.impacts_a, m.impacts_b) - std::min(m.impacts_a, m.impacts_b), 5u);
}

// GSL's dense output (reference/gsl_backend.cpp): steps pass the samples where the
// interpolants agree, and the samples there are interpolated. On the book scene, against
// the same solver with every sample ending a step (dense_output = false) and against CVODE
// at rtol 1e-13:
//  - at rtol 1e-8 most samples are interpolated, the run costs fewer evaluations, and
//    the two GSL runs differ by no more than GSL's own error;
//  - at rtol 1e-13 (the cross-check's setting) it is no less accurate against CVODE.
TEST(GslDenseOutput, InterpolatedSamplesCostLessAndKeepTheAccuracy) {
    const Plan<double> plan = compile_plan<double>(book_text_scene(20));
    const std::vector<double> t = uniform_sample_times(30.0, 0.1);
    const ReferenceResult cv = integrate_reference(plan, t, options_for(ReferenceSolver::cvode_adams, 1e-13, 1e-12));
    for (double rtol : {1e-8, 1e-13}) {
        ReferenceOptions on = options_for(ReferenceSolver::gsl_rk8pd, rtol, 1e-12), off = on;
        off.dense_output = false;
        const ReferenceResult a = integrate_reference(plan, t, on), b = integrate_reference(plan, t, off);
        const double samples = double(plan.particle_count() * (t.size() - 1));
        const TrajectoryError ab = compare_trajectories(a.trajectory, b.trajectory, plan.world);
        const TrajectoryError ac = compare_trajectories(cv.trajectory, a.trajectory, plan.world);
        const TrajectoryError bc = compare_trajectories(cv.trajectory, b.trajectory, plan.world);
        std::printf("[measured] gsl dense output, rtol %.0e: %.1f%% of samples interpolated; evaluations %ld vs %ld "
                    "(%.3f); on vs off %.3e m; vs cvode 1e-13: on %.3e m, off %.3e m\n",
                    rtol, 100.0 * double(a.stats.interpolated) / samples, a.stats.rhs_evals, b.stats.rhs_evals,
                    double(a.stats.rhs_evals) / double(b.stats.rhs_evals), ab.max_position_error, ac.max_position_error,
                    bc.max_position_error);
        EXPECT_EQ(b.stats.interpolated, 0);
        if (rtol == 1e-8) {
            // Measured: 67.0 % interpolated, 0.760 of the evaluations (0.855 before the
            // events' near-root RK4 steps), on vs off 2.3e-8 m (GSL's own error estimate at
            // 1e-8: 1.8e-8 to 2.3e-8 m).
            EXPECT_GT(double(a.stats.interpolated) / samples, 0.4);
            EXPECT_LT(double(a.stats.rhs_evals) / double(b.stats.rhs_evals), 0.95);
            EXPECT_LT(ab.max_position_error, 2e-7);
        } else {
            // Measured: 8.0 % interpolated, 0.915 of the evaluations (1.003 before the
            // events' near-root RK4 steps), on vs off 1.4e-11 m (2.2e-12 m with the events'
            // Newton guess on the cubic: the root times move within their 1e-13 s and
            // impacts amplify it), 2.947e-9 m against CVODE with and 2.957e-9 m without.
            EXPECT_LT(double(a.stats.rhs_evals) / double(b.stats.rhs_evals), 1.03);
            EXPECT_LT(ab.max_position_error, 2e-10);
            EXPECT_LT(ac.max_position_error, bc.max_position_error + 1e-10);
        }
    }
}

// The book-code preset, whose obstacles have the 1 m overlap tolerance: contact on the
// shell, the move in to touching and the re-approach inside the shell are the same in
// both solvers. 40 particles, 30 s, rtol 1e-13: measured max 4.9e-9 m, impacts 334 / 329
// (the difference is bounces at the rest threshold, as above; 2x margin on it).
TEST(ReferenceCrossCheck, CvodeAgreesWithGslOnTheBookCodeShell) {
    const Plan<double> plan = compile_plan<double>(load_scene_file(
        std::string(EULERLAB_SCENES_DIR) + "/book-code.toml", {"run.scalar=\"double\"", "particles.count=40"}));
    const std::vector<double> t = uniform_sample_times(30.0, 0.1);
    const ReferenceResult cv = integrate_reference(plan, t, options_for(ReferenceSolver::cvode_adams, 1e-13, 1e-12));
    const ReferenceResult gs = integrate_reference(plan, t, options_for(ReferenceSolver::gsl_rk8pd, 1e-13, 1e-12));
    const TrajectoryError e = compare_trajectories(cv.trajectory, gs.trajectory, plan.world);
    const EventMatch m = match_events(cv.trajectory, gs.trajectory, plan.particle_count());
    std::printf("[measured] cvode vs gsl, book-code, rtol 1e-13: max %.3e m; impacts %zu / %zu; first impact "
                "time max %.3e s\n",
                e.max_position_error, m.impacts_a, m.impacts_b, m.first_impact_time_error_max);
    EXPECT_LT(e.max_position_error, 5e-8);  // measured 4.9e-9 m
    EXPECT_EQ(m.first_target_mismatches, 0u);
    EXPECT_LE(std::max(m.impacts_a, m.impacts_b) - std::min(m.impacts_a, m.impacts_b), 10u);  // measured 5
}

TEST(ReferenceCrossCheck, OtherSolversAgreeWithCvodeAdams) {
    const Plan<double> plan = compile_plan<double>(book_text_scene(10));
    const std::vector<double> t = uniform_sample_times(30.0, 0.1);
    const ReferenceResult ad = integrate_reference(plan, t, options_for(ReferenceSolver::cvode_adams, 1e-12, 1e-12));
    for (ReferenceSolver s : {ReferenceSolver::cvode_bdf, ReferenceSolver::arkode_erk}) {
        const ReferenceResult r = integrate_reference(plan, t, options_for(s, 1e-12, 1e-12));
        const TrajectoryError e = compare_trajectories(ad.trajectory, r.trajectory, plan.world);
        std::printf("[measured] cvode_adams vs %s, book scene (10 particles), rtol 1e-12: max %.3e m\n", to_string(s),
                    e.max_position_error);
        EXPECT_LT(e.max_position_error, 2e-6) << to_string(s);  // measured 1.3e-7 (bdf), 1.0e-7 (arkode)
    }
}

// CVODE's counters restart at every CVodeReInit; the reference adds them up before each
// one. Our own count of right-hand side calls must equal the sum (Adams with fixed-point
// iteration calls f only through the counted paths).
TEST(ReferenceStats, CountersAccumulateAcrossReinits) {
    Scene sc = bare_scene();
    sc.particle.push_back(particle_at(500.0, 110.1));
    sc.gravity = GravityDef{};
    sc.ground = GroundDef{100.0, 0.6};
    const Plan<double> plan = compile_plan<double>(sc);
    const ReferenceOptions o = options_for(ReferenceSolver::cvode_adams);
    // Before the first impact (t1 = 1.43 s): one segment.
    const ReferenceResult one = integrate_reference(plan, uniform_sample_times(1.0, 0.1), o);
    const ReferenceResult all = integrate_reference(plan, uniform_sample_times(8.0, 0.1), o);
    std::printf("[measured] counters: first segment %ld rhs, %ld steps; all %ld rhs, %ld steps, %ld roots, %ld reinits\n",
                one.stats.rhs_evals, one.stats.steps, all.stats.rhs_evals, all.stats.steps, all.stats.root_evals,
                all.stats.reinits);
    EXPECT_EQ(one.stats.reinits, 0);
    EXPECT_EQ(all.stats.reinits, 24);  // one per impact
    EXPECT_EQ(all.stats.restarts_ground, 24);  // and counted as a ground impact
    EXPECT_EQ(all.stats.restarts_obstacle + all.stats.restarts_wrap + all.stats.restarts_contacts +
                  all.stats.restarts_placed + all.stats.restarts_repeat_root + all.stats.restarts_unchanged,
              0);
    EXPECT_GT(all.stats.rhs_evals, 3 * one.stats.rhs_evals);
    EXPECT_GT(all.stats.steps, 3 * one.stats.steps);
    EXPECT_EQ(one.stats.rhs_evals, one.stats.rhs_calls);
    EXPECT_EQ(all.stats.rhs_evals, all.stats.rhs_calls);
    EXPECT_GT(all.stats.root_evals, all.stats.steps);
    for (ReferenceSolver s : {ReferenceSolver::cvode_bdf, ReferenceSolver::arkode_erk, ReferenceSolver::gsl_rk8pd}) {
        const ReferenceResult r = integrate_reference(plan, uniform_sample_times(8.0, 0.1), options_for(s));
        EXPECT_EQ(r.stats.reinits, 24) << to_string(s);
        EXPECT_GT(r.stats.steps, 24) << to_string(s);
        EXPECT_EQ(r.stats.rhs_evals, r.stats.rhs_calls) << to_string(s);
        EXPECT_GT(r.stats.root_evals, r.stats.steps) << to_string(s);
    }
}

// A NaN must stop the run with an error naming the particle and the time, quickly.
class NonFinite : public ::testing::TestWithParam<ReferenceSolver> {};

TEST_P(NonFinite, NaNVelocityIsAnError) {
    Plan<double> plan = compile_plan<double>(book_text_scene(5));
    plan.initial.vy[3] = std::numeric_limits<double>::quiet_NaN();
    const auto start = std::chrono::steady_clock::now();
    try {
        integrate_reference(plan, uniform_sample_times(30.0, 0.1), options_for(GetParam()));
        FAIL() << "no exception";
    } catch (const ReferenceFailure& f) {
        EXPECT_EQ(f.particle(), 3u);
        EXPECT_EQ(f.time(), 0.0);
        EXPECT_NE(std::string(f.what()).find("particle 3"), std::string::npos) << f.what();
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

// A NaN that appears in the right-hand side (not in the state): the solver must stop,
// not shrink its step forever.
TEST_P(NonFinite, NaNInTheRightHandSideIsAnError) {
    Scene sc = bare_scene();
    sc.particle.push_back(particle_at(100.0, 500.0, 1.0, 0.0));
    sc.particle.push_back(particle_at(200.0, 500.0, 1.0, 0.0));
    sc.gravity = GravityDef{};
    sc.drag = DragDef{};
    sc.ground = GroundDef{};
    Plan<double> plan = compile_plan<double>(sc);
    plan.props.area[1] = std::numeric_limits<double>::quiet_NaN();
    const auto start = std::chrono::steady_clock::now();
    try {
        integrate_reference(plan, uniform_sample_times(10.0, 0.1), options_for(GetParam()));
        FAIL() << "no exception";
    } catch (const ReferenceFailure& f) {
        EXPECT_EQ(f.particle(), 1u);
        const std::string what = f.what();
        EXPECT_NE(what.find("particle 1"), std::string::npos) << what;
        EXPECT_NE(what.find("non-finite right-hand side"), std::string::npos) << what;
        EXPECT_NE(what.find("t = "), std::string::npos) << what;
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

INSTANTIATE_TEST_SUITE_P(Solvers, NonFinite,
                         ::testing::Values(ReferenceSolver::cvode_adams, ReferenceSolver::cvode_bdf,
                                           ReferenceSolver::arkode_erk, ReferenceSolver::gsl_rk8pd),
                         [](const ::testing::TestParamInfo<ReferenceSolver>& p) { return std::string(to_string(p.param)); });

// Same numbers whatever the thread count.
TEST(ReferenceThreads, ResultsDoNotDependOnTheThreadCount) {
    const Plan<double> plan = compile_plan<double>(book_text_scene(12));
    const std::vector<double> t = uniform_sample_times(30.0, 0.1);
    for (ReferenceSolver s : {ReferenceSolver::cvode_adams, ReferenceSolver::gsl_rk8pd, ReferenceSolver::arkode_erk,
                              ReferenceSolver::cvode_bdf}) {
        ReferenceOptions o = options_for(s);
        const ReferenceResult a = integrate_reference(plan, t, o);
        o.threads = 3;
        const ReferenceResult b = integrate_reference(plan, t, o);
        const TrajectoryError e = compare_trajectories(a.trajectory, b.trajectory, plan.world);
        EXPECT_EQ(e.max_position_error, 0.0) << to_string(s);
        EXPECT_EQ(e.max_velocity_error, 0.0) << to_string(s);
        ASSERT_EQ(a.trajectory.events.size(), b.trajectory.events.size());
        for (std::size_t i = 0; i < a.trajectory.events.size(); ++i) {
            EXPECT_EQ(a.trajectory.events[i].t, b.trajectory.events[i].t);
            EXPECT_EQ(a.trajectory.events[i].id, b.trajectory.events[i].id);
        }
        EXPECT_EQ(a.stats.rhs_evals, b.stats.rhs_evals);
    }
}

TEST(ReferenceErrorEstimate, TighterRunIsClose) {
    const Plan<double> plan = compile_plan<double>(book_text_scene(10));
    const std::vector<double> t = uniform_sample_times(30.0, 0.1);
    const ReferenceOptions o = options_for(ReferenceSolver::cvode_adams, 1e-10, 1e-12);
    const ReferenceResult r = integrate_reference(plan, t, o);
    const ReferenceErrorEstimate est = reference_error_estimate(plan, t, o, r);
    std::printf("[measured] error estimate, rtol 1e-10 vs 1e-12: %.3e m, %.3e m/s\n", est.max_position_error,
                est.max_velocity_error);
    EXPECT_EQ(est.tight.rtol, 1e-12);
    EXPECT_EQ(est.tight.atol, 1e-14);
    EXPECT_GT(est.max_position_error, 0.0);
    EXPECT_LT(est.max_position_error, 2e-5);  // measured 1.7e-6 m
}

TEST(ReferenceCompare, WrapAwareDifferences) {
    Trajectory a, b;
    a.t = b.t = {0.0};
    a.samples.resize(1);
    b.samples.resize(1);
    a.samples[0].resize(1);
    b.samples[0].resize(1);
    a.samples[0].x[0] = 1023.9;
    b.samples[0].x[0] = 0.1;
    a.samples[0].y[0] = b.samples[0].y[0] = 300.0;
    WorldDef w;
    w.wrap_x = true;
    EXPECT_NEAR(compare_trajectories(a, b, w).max_position_error, 0.2, 1e-12);
    w.wrap_x = false;
    EXPECT_NEAR(compare_trajectories(a, b, w).max_position_error, 1023.8, 1e-9);
    b.t = {1.0};
    EXPECT_THROW(compare_trajectories(a, b, w), std::invalid_argument);
}

TEST(ReferenceCompare, EventMatching) {
    Trajectory a, b;
    a.events = {{1.0, 0, EventKind::ground, -1, -3.0, 1.8}, {2.0, 0, EventKind::ground, -1, -1.8, 1.0},
                {0.5, 1, EventKind::obstacle, 4, -2.0, 1.0}, {0.7, 1, EventKind::wrap, -1, 3.0, 3.0}};
    b.events = {{1.0 + 1e-6, 0, EventKind::ground, -1, -3.0, 1.8}, {0.5 - 3e-6, 1, EventKind::obstacle, 4, -2.0, 1.0},
                {4.0, 2, EventKind::ground, -1, -1.0, 0.5}};
    const EventMatch m = match_events(a, b, 3);
    EXPECT_EQ(m.impacts_a, 3u);
    EXPECT_EQ(m.impacts_b, 3u);
    EXPECT_EQ(m.wraps_a, 1u);
    EXPECT_EQ(m.particles_matched, 2u);
    EXPECT_EQ(m.particles_unmatched, 1u);
    EXPECT_NEAR(m.first_impact_time_error_max, 3e-6, 1e-15);
    EXPECT_NEAR(m.first_impact_time_error_mean, 2e-6, 1e-15);
}

TEST(ReferenceOptionsTest, BadInputIsRejected) {
    const Plan<double> plan = compile_plan<double>(book_text_scene(1));
    EXPECT_THROW(integrate_reference(plan, {1.0, 2.0}, ReferenceOptions{}), std::invalid_argument);
    EXPECT_THROW(integrate_reference(plan, {0.0, 2.0, 1.0}, ReferenceOptions{}), std::invalid_argument);
    ReferenceOptions o;
    o.rtol = 0.0;
    EXPECT_THROW(integrate_reference(plan, {0.0, 1.0}, o), std::invalid_argument);
    EXPECT_EQ(parse_reference_solver("gsl"), ReferenceSolver::gsl_rk8pd);
    EXPECT_EQ(parse_reference_solver("cvode"), ReferenceSolver::cvode_adams);
    EXPECT_FALSE(parse_reference_solver("euler").has_value());
    const std::vector<double> t = uniform_sample_times(1.0, 0.3);
    ASSERT_EQ(t.size(), 5u);
    EXPECT_EQ(t.back(), 1.0);
    EXPECT_EQ(uniform_sample_times(30.0, 0.1).size(), 301u);
}

}  // namespace
}  // namespace eulerlab
