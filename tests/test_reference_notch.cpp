// A ball dropped into the notch between two obstacles: the reference resolves a contact
// that leaves the particle approaching the other obstacle's contact shell as one
// simultaneous contact on the corner (reference/contact_resolution.h), as the split
// contacts do (sim/split_contacts.h), and the ball is held there.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "reference/compare.h"
#include "reference/reference.h"
#include "sim/run.h"
#include "test_reference_scenes.h"

namespace eulerlab {
namespace {

using testing::bare_scene;
using testing::obstacle_at;
using testing::options_for;
using testing::particle_at;

constexpr double kR = 20.0, kr = 0.1, kE = 0.2, kTEnd = 5.0, kSample = 0.01;
const double kCornerY = 300.0 + std::sqrt((kR + kr) * (kR + kr) - kR * kR);  // surfaces R + r meet at x = 500

// Obstacles at (480, 300) and (520, 300), infinite mass, e = 0.2; the ball from rest at
// (500.7, 330), gravity only (/tmp/notch.toml of the bug report, built here).
Scene notch_scene(double tolerance) {
    Scene s = bare_scene();
    s.world.width = 1024.0;
    s.world.height = 768.0;
    s.gravity = GravityDef{};
    ParticleDef p = particle_at(500.7, 330.0);
    p.radius = kr;
    s.particle.push_back(p);
    for (const double x : {480.0, 520.0}) {
        ObstacleDef o = obstacle_at(x, 300.0, kR, std::numeric_limits<double>::infinity(), kE);
        o.overlap_tolerance = tolerance;
        s.obstacle.push_back(o);
    }
    s.run.t_end = kTEnd;
    s.run.dt = kSample;
    s.run.integrator = IntegratorKind::heun;
    s.run.collisions = CollisionMode::split;
    s.run.response = ResponseMode::impulse;
    return s;
}

class Notch : public ::testing::TestWithParam<ReferenceSolver> {};

// Before the fix, with the 1 m shell: the third impact (on obstacle 1) turned the ball
// towards obstacle 0 while it was inside 0's shell, no event followed, and it fell
// through obstacle 0 (at t = 5 s: (487.6, 238.1), -37.8 m/s). Now that impact is a
// contact on both (4 events); without the shell the ball bounces across the notch until
// the rest rule holds it (16 events).
TEST_P(Notch, ReferenceHoldsTheBallOnTheCorner) {
    for (const double tol : {1.0, 0.0}) {
        const Plan<double> plan = compile_plan<double>(notch_scene(tol));
        const ReferenceResult res =
            integrate_reference(plan, uniform_sample_times(kTEnd, kSample), options_for(GetParam()));
        const Trajectory& tr = res.trajectory;
        const State<double>& end = tr.samples.back();
        const double x = end.x[0], y = end.y[0];
        std::printf("[measured] notch %s tol %g m: end (%.13g, %.13g), v (%g, %g), %zu events, last at %.4f s\n",
                    to_string(GetParam()), tol, x, y, end.vx[0], end.vy[0], tr.events.size(),
                    tr.events.empty() ? 0.0 : tr.events.back().t);
        EXPECT_NEAR(x, 500.0, 1e-9) << tol;
        EXPECT_NEAR(y, kCornerY, 1e-9) << tol;  // the corner, to the rest rule's last bounce
        EXPECT_EQ(end.vx[0], 0.0) << tol;
        EXPECT_EQ(end.vy[0], 0.0) << tol;
        // Above both obstacles all the way: never below the corner.
        for (const State<double>& q : tr.samples) ASSERT_GT(q.y[0], kCornerY - 1e-9) << tol;
        ASSERT_FALSE(tr.events.empty());
        EXPECT_LT(tr.events.back().t, 3.0) << tol;  // held: nothing in the last 2 s
    }
}

// The same contact law: the reference against split (heun, dt 0.01 s, double) sampled
// every step. Measured (cvode and gsl): max 2.8e-13 m at tol 1 m (rounding; the same 4
// impacts), 8.5e-11 m at tol 0 (the split run has 23 impacts, the reference 16: the
// last bounces, below 1e-10 m, differ); bounds about 10x that.
TEST_P(Notch, AgreesWithSplitContacts) {
    for (const double tol : {1.0, 0.0}) {
        const Plan<double> plan = compile_plan<double>(notch_scene(tol));
        const Trajectory ref =
            integrate_reference(plan, uniform_sample_times(kTEnd, kSample), options_for(GetParam())).trajectory;
        RunOptions ro;
        ro.steps_per_sample = 1;
        Trajectory sim;
        ASSERT_FALSE(run_simulation<double>(plan, ro, collect_into<double>(sim)).instability);
        const TrajectoryError err = compare_trajectories(sim, ref, plan.world);
        std::printf("[measured] notch %s tol %g m: split against reference max %.3e m, final %.3e m\n",
                    to_string(GetParam()), tol, err.max_position_error, err.final_position_error);
        EXPECT_LT(err.max_position_error, tol > 0.0 ? 3e-12 : 1e-9) << tol;
    }
}

INSTANTIATE_TEST_SUITE_P(Solvers, Notch, ::testing::Values(ReferenceSolver::cvode_adams, ReferenceSolver::gsl_rk8pd),
                         [](const ::testing::TestParamInfo<ReferenceSolver>& p) { return testing::solver_name(p.param); });

}  // namespace
}  // namespace eulerlab
