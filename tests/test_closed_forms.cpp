// The reference solvers against the closed forms of reference/closed_forms.h, at a tight
// tolerance (rtol 1e-12, atol 1e-12). Every threshold is a measured error times a stated
// margin; the measured values (build-ref, Release, GCC 12, x86-64) are in the comments
// and printed by the tests as "[measured]" lines.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "reference/closed_forms.h"
#include "reference/reference.h"
#include "sim/forces.h"
#include "test_reference_scenes.h"

namespace eulerlab {
namespace {

using testing::bare_scene;
using testing::options_for;
using testing::particle_at;

constexpr double kG = 9.8;

struct Errors {
    double position = 0.0, velocity = 0.0;
};

// Per-solver limits: {position m, velocity m/s}.
using Limits = std::map<ReferenceSolver, Errors>;

class ClosedForm : public ::testing::TestWithParam<ReferenceSolver> {
protected:
    ReferenceOptions opt() const { return options_for(GetParam(), 1e-12, 1e-12); }

    void expect_within(const char* what, const Errors& e, const Limits& limits) const {
        std::printf("[measured] %s %s: position %.3e m, velocity %.3e m/s\n", what, to_string(GetParam()),
                    e.position, e.velocity);
        const Errors& lim = limits.at(GetParam());
        EXPECT_LT(e.position, lim.position) << what;
        EXPECT_LT(e.velocity, lim.velocity) << what;
    }
};

template <class Exact>
Errors max_errors(const ReferenceResult& r, Exact exact) {
    Errors e;
    for (std::size_t k = 0; k < r.trajectory.t.size(); ++k) {
        const State<double>& s = r.trajectory.samples[k];
        double x, y, vx, vy;
        exact(r.trajectory.t[k], x, y, vx, vy);
        e.position = std::max(e.position, std::hypot(s.x[0] - x, s.y[0] - y));
        e.velocity = std::max(e.velocity, std::hypot(s.vx[0] - vx, s.vy[0] - vy));
    }
    return e;
}

// k = ½ rho A Cd of the default particle (r = 0.1 m) in the default air.
double book_drag_constant() {
    const DragDef d;
    return drag_constant(0.5 * d.air_density, projected_area(0.1), d.coefficient);
}

// Limits: the measured error times 10, rounded up to 1, 2 or 5 x 10^k. Measured values
// {position m, velocity m/s} in the comments. CVODE's errors follow rtol x the distance
// travelled (global error of a local-error control); GSL's rk8pd is more accurate than
// asked on these smooth problems (its samples, interpolated, to half the tolerance);
// ARKODE's are those of its degree-5 Hermite dense output.
using S = ReferenceSolver;
const Limits FREE_FALL_LIMITS = {
    {S::cvode_adams, {1e-11, 5e-13}},  // 7.96e-13, 2.84e-14
    {S::gsl_rk8pd, {2e-12, 5e-13}},    // 1.14e-13, 2.13e-14
    {S::arkode_erk, {1e-10, 1e-11}},   // 9.72e-12, 9.66e-13
    {S::cvode_bdf, {1e-10, 2e-13}},    // 5.12e-12, 1.42e-14
};
const Limits DRAG_FALL_LIMITS = {
    {S::cvode_adams, {1e-9, 5e-10}},   // 8.55e-11, 4.36e-11
    // GSL: 2.37e-11, 1.51e-11 since its samples are interpolated where the interpolants
    // agree to half the tolerance (rtol 1e-12 of the 522 m fallen: 2.6e-10 m, ten times
    // the error); 1.82e-12, 2.45e-13 when every sample ends a step (dense_output = false,
    // held to the old limits below).
    {S::gsl_rk8pd, {5e-10, 2e-10}},
    {S::arkode_erk, {5e-9, 5e-9}},     // 4.18e-10, 2.81e-10
    {S::cvode_bdf, {2e-8, 5e-9}},      // 1.85e-9, 3.43e-10
};
const Limits DRAG_RISE_LIMITS = {
    {S::cvode_adams, {1e-8, 2e-9}},    // 5.97e-10, 1.25e-10
    {S::gsl_rk8pd, {2e-12, 2e-13}},    // 1.14e-13, 1.42e-14
    {S::arkode_erk, {2e-8, 2e-7}},     // 1.80e-9, 1.29e-8
    {S::cvode_bdf, {5e-8, 2e-8}},      // 2.11e-9, 1.13e-9
};
const Limits COAST_LIMITS = {
    {S::cvode_adams, {1e-8, 2e-9}},    // 8.13e-10, 1.15e-10
    {S::gsl_rk8pd, {2e-11, 2e-12}},    // 1.05e-12, 1.24e-13
    {S::arkode_erk, {1e-6, 2e-7}},     // 6.49e-8, 1.94e-8
    {S::cvode_bdf, {1e-7, 1e-8}},      // 8.26e-9, 6.73e-10
};
// Bouncing ball: {impact time s, approach/rebound speed m/s}, worst over the 24 impacts.
// The worst is the last, smallest bounce (1.1e-4 m/s): a position error at the atol level
// (1e-12 m) moves its root by atol / |vn| ~ 1e-8 s. rk8pd integrates the parabola exactly.
const Limits BOUNCE_TIME_LIMITS = {
    {S::cvode_adams, {2e-7, 5e-7}},    // 1.54e-8, 4.60e-8
    {S::gsl_rk8pd, {5e-11, 2e-11}},    // 3.01e-12, 1.13e-12
    {S::arkode_erk, {5e-11, 2e-11}},   // 4.40e-12, 1.94e-12
    {S::cvode_bdf, {2e-6, 5e-6}},      // 1.12e-7, 3.10e-7
};
const std::map<S, double> BOUNCE_HEIGHT_LIMIT = {
    {S::cvode_adams, 2e-11},  // 1.85e-12 m
    {S::gsl_rk8pd, 1e-11},    // 7.40e-13 m
    {S::arkode_erk, 1e-11},   // 7.53e-13 m
    {S::cvode_bdf, 1e-10},    // 7.44e-12 m
};

TEST_P(ClosedForm, FreeFall) {
    Scene sc = bare_scene();
    sc.particle.push_back(particle_at(100.0, 500.0, 3.0, 20.0));
    sc.gravity = GravityDef{};
    const Plan<double> plan = compile_plan<double>(sc);
    const ReferenceResult r = integrate_reference(plan, uniform_sample_times(10.0, 0.5), opt());
    const Errors e = max_errors(r, [](double t, double& x, double& y, double& vx, double& vy) {
        x = closed_form::free_fall_position(100.0, 3.0, 0.0, t);
        y = closed_form::free_fall_position(500.0, 20.0, -kG, t);
        vx = 3.0;
        vy = closed_form::free_fall_velocity(20.0, -kG, t);
    });
    expect_within("free fall", e, FREE_FALL_LIMITS);
}

// {time s, speed m/s} of the first impact; measured values in the comments.
const Limits DROP_ONTO_GROUND_LIMITS = {
    {S::cvode_adams, {2e-11, 2e-10}},  // 1.43e-12, 1.54e-11
    {S::gsl_rk8pd, {1e-12, 5e-12}},    // 7.82e-14, 3.13e-13
    {S::arkode_erk, {5e-11, 1e-9}},    // 3.90e-12, 7.65e-11
    {S::cvode_bdf, {1e-9, 2e-9}},      // 5.62e-11, 1.45e-10
};

TEST_P(ClosedForm, FallFromRestWithDrag) {
    Scene sc = bare_scene();
    sc.particle.push_back(particle_at(0.0, 10000.0));
    sc.gravity = GravityDef{};
    sc.drag = DragDef{};
    const Plan<double> plan = compile_plan<double>(sc);
    const double vt = closed_form::terminal_speed(1.0, kG, book_drag_constant());
    const auto exact = [vt](double t, double& x, double& y, double& vx, double& vy) {
        x = 0.0;
        y = closed_form::drag_fall_position(10000.0, vt, kG, t);
        vx = 0.0;
        vy = closed_form::drag_fall_velocity(vt, kG, t);
    };
    const ReferenceResult r = integrate_reference(plan, uniform_sample_times(20.0, 0.25), opt());
    expect_within("fall from rest with drag", max_errors(r, exact), DRAG_FALL_LIMITS);
    if (GetParam() == ReferenceSolver::gsl_rk8pd) {
        // The integration itself, every sample ending a step: the limits from before the
        // dense output (measured 1.82e-12 m, 2.45e-13 m/s).
        ReferenceOptions o = opt();
        o.dense_output = false;
        const Errors es = max_errors(integrate_reference(plan, uniform_sample_times(20.0, 0.25), o), exact);
        std::printf("[measured] fall from rest with drag, gsl without dense output: position %.3e m, velocity %.3e m/s\n",
                    es.position, es.velocity);
        EXPECT_LT(es.position, 2e-11);
        EXPECT_LT(es.velocity, 5e-12);
    }
}

// A drop from rest with drag onto the ground (y = 100 m, e = 0.6): the first impact at
// the closed form's time, y(t*) = 100 + r, i.e. t* = (vt/g) acosh(exp(g (y0 - 100 - r)/vt²)),
// and speed vt tanh(g t*/vt). The event is located on the solver's own solution, so the
// time error is that of the position over the speed, plus the location tolerance.
// For GSL also at rtol 1e-5 (where the Hermite guess is farthest from the crossing) and
// without the dense output, which locates the event on rk8pd probes alone: the near-root
// RK4 steps (reference/gsl_backend.cpp) must keep the time and cost fewer evaluations.
TEST_P(ClosedForm, DragFallHitsTheGroundAtTheClosedFormTime) {
    const double y0 = 600.0, r = 0.1;
    Scene sc = bare_scene();
    sc.particle.push_back(particle_at(0.0, y0));
    sc.gravity = GravityDef{};
    sc.drag = DragDef{};
    sc.ground = GroundDef{};
    const Plan<double> plan = compile_plan<double>(sc);
    const double vt = closed_form::terminal_speed(1.0, kG, book_drag_constant());
    const double t_hit = vt / kG * std::acosh(std::exp(kG * (y0 - 100.0 - r) / (vt * vt)));
    const double v_hit = vt * std::tanh(kG * t_hit / vt);
    const auto first_impact = [&](const ReferenceOptions& o, long& evals) {
        const ReferenceResult res = integrate_reference(plan, {0.0, t_hit + 0.05}, o);
        evals = res.stats.rhs_evals;
        EXPECT_EQ(res.trajectory.events.size(), 1u);
        return res.trajectory.events.empty() ? ImpactEvent{} : res.trajectory.events[0];
    };
    long evals = 0;
    const ImpactEvent e = first_impact(opt(), evals);
    const double time_error = std::fabs(e.t - t_hit), speed_error = std::fabs(std::fabs(e.vn_in) - v_hit);
    std::printf("[measured] drag fall onto the ground %s: t* %.15g s, time error %.3e s, speed error %.3e m/s\n",
                to_string(GetParam()), t_hit, time_error, speed_error);
    EXPECT_LT(time_error, DROP_ONTO_GROUND_LIMITS.at(GetParam()).position);  // here: {s, m/s}
    EXPECT_LT(speed_error, DROP_ONTO_GROUND_LIMITS.at(GetParam()).velocity);
    if (GetParam() == ReferenceSolver::gsl_rk8pd) {
        for (double rtol : {1e-12, 1e-5}) {
            ReferenceOptions on = options_for(GetParam(), rtol, 1e-12), off = on;
            off.dense_output = false;
            long evals_on = 0, evals_off = 0;
            const ImpactEvent a = first_impact(on, evals_on), b = first_impact(off, evals_off);
            std::printf("[measured]   gsl rtol %.0e: time error %.3e s, with the near-root steps minus on probes "
                        "alone %.3e s; speed error %.3e m/s, difference %.3e m/s; evaluations %ld, %ld\n",
                        rtol, a.t - t_hit, a.t - b.t, std::fabs(a.vn_in) - v_hit, a.vn_in - b.vn_in, evals_on, evals_off);
            // Measured: the same time at both tolerances, speeds 3.6e-15 and 4.9e-13 m/s apart,
            // and 17 evaluations fewer for the one event (645 against 662, 190 against 207).
            // The two paths locate the same crossing, each to 1e-13 s; half the saving is
            // the limit.
            EXPECT_LE(std::fabs(a.t - b.t), 2e-13);
            EXPECT_LE(std::fabs(a.vn_in - b.vn_in), 1e-11);
            EXPECT_LE(evals_on, evals_off - 8);
        }
    }
}

TEST_P(ClosedForm, ThrownUpwardWithDrag) {
    const double v0 = 60.0;
    Scene sc = bare_scene();
    sc.particle.push_back(particle_at(0.0, 200.0, 0.0, v0));
    sc.gravity = GravityDef{};
    sc.drag = DragDef{};
    const Plan<double> plan = compile_plan<double>(sc);
    const double vt = closed_form::terminal_speed(1.0, kG, book_drag_constant());
    const double t_apex = closed_form::drag_rise_apex_time(v0, vt, kG);
    const ReferenceResult r = integrate_reference(plan, uniform_sample_times(t_apex, 0.1), opt());
    const Errors e = max_errors(r, [&](double t, double& x, double& y, double& vx, double& vy) {
        x = 0.0;
        y = closed_form::drag_rise_position(200.0, v0, vt, kG, t);
        vx = 0.0;
        vy = closed_form::drag_rise_velocity(v0, vt, kG, t);
    });
    expect_within("thrown upward with drag", e, DRAG_RISE_LIMITS);
    // The apex height formula is the position formula at t_apex.
    const double apex = r.trajectory.samples.back().y[0] - 200.0;
    EXPECT_NEAR(apex, closed_form::drag_rise_apex_height(v0, vt, kG), DRAG_RISE_LIMITS.at(GetParam()).position);
}

TEST_P(ClosedForm, HorizontalCoastingWithDrag) {
    const double v0 = 40.0;
    Scene sc = bare_scene();
    sc.particle.push_back(particle_at(10.0, 300.0, v0, 0.0));
    sc.drag = DragDef{};
    const Plan<double> plan = compile_plan<double>(sc);
    const double k = book_drag_constant();
    const ReferenceResult r = integrate_reference(plan, uniform_sample_times(30.0, 0.5), opt());
    const Errors e = max_errors(r, [&](double t, double& x, double& y, double& vx, double& vy) {
        x = closed_form::coast_position(10.0, v0, k, 1.0, t);
        y = 300.0;
        vx = closed_form::coast_velocity(v0, k, 1.0, t);
        vy = 0.0;
    });
    expect_within("horizontal coasting with drag", e, COAST_LIMITS);
}

// The bouncing ball without drag: impact times, approach and rebound speeds, heights at
// the samples, and the end of the Zeno sequence, against the closed forms.
TEST_P(ClosedForm, BouncingBall) {
    const double h = 10.0, e = 0.6, ground = 100.0, r0 = 0.1;
    Scene sc = bare_scene();
    sc.particle.push_back(particle_at(500.0, ground + r0 + h));
    sc.gravity = GravityDef{};
    sc.ground = GroundDef{ground, e};
    const Plan<double> plan = compile_plan<double>(sc);
    const ReferenceOptions o = opt();
    const double T = closed_form::zeno_time(h, kG, e);
    const ReferenceResult r = integrate_reference(plan, uniform_sample_times(8.0, 0.01), o);
    const EventLog& ev = r.trajectory.events;
    ASSERT_FALSE(ev.empty());

    // Impacts until the first rebound below rest_speed, which is the last one (rest).
    const double v1 = closed_form::bounce_first_impact_speed(h, kG);
    const int expected = static_cast<int>(std::floor(std::log(o.rest_speed / v1) / std::log(e))) + 1;
    ASSERT_EQ(static_cast<int>(ev.size()), expected);
    double dt_max = 0.0, dv_max = 0.0;
    for (int n = 1; n <= expected; ++n) {
        const ImpactEvent& x = ev[n - 1];
        EXPECT_EQ(x.kind, EventKind::ground);
        dt_max = std::max(dt_max, std::fabs(x.t - closed_form::bounce_impact_time(h, kG, e, n)));
        dv_max = std::max(dv_max, std::fabs(-x.vn_in - closed_form::bounce_approach_speed(h, kG, e, n)));
        if (n < expected) dv_max = std::max(dv_max, std::fabs(x.vn_out - closed_form::bounce_rebound_speed(h, kG, e, n)));
    }
    EXPECT_EQ(ev.back().vn_out, 0.0);  // at rest
    EXPECT_LT(-ev.back().vn_in * e, o.rest_speed);
    std::printf("[measured] bouncing ball %s: %d impacts, impact time error %.3e s, speed error %.3e m/s\n",
                to_string(GetParam()), expected, dt_max, dv_max);
    EXPECT_LT(dt_max, BOUNCE_TIME_LIMITS.at(GetParam()).position);
    EXPECT_LT(dv_max, BOUNCE_TIME_LIMITS.at(GetParam()).velocity);

    // Rest comes early by the bounces the threshold drops: less than 2 u / (g (1 - e)),
    // u < rest_speed (reference.h).
    const double early = T - ev.back().t;
    const double bound = 2.0 * o.rest_speed / (kG * (1.0 - e));
    std::printf("[measured] bouncing ball %s: rest at %.15g s, Zeno time %.15g s, early by %.3e s (bound %.3e s)\n",
                to_string(GetParam()), ev.back().t, T, early, bound);
    EXPECT_GT(early, -1e-12);
    EXPECT_LT(early, bound);

    // Heights at the samples, against the closed form (which keeps bouncing below the
    // threshold: at most rest_speed²/(2g) = 5.1e-10 m).
    double dy = 0.0;
    for (std::size_t k = 0; k < r.trajectory.t.size(); ++k) {
        const double y = r.trajectory.samples[k].y[0] - (ground + r0);
        dy = std::max(dy, std::fabs(y - closed_form::bounce_height(h, kG, e, r.trajectory.t[k])));
        ASSERT_GE(y, 0.0) << "below the ground at t = " << r.trajectory.t[k];
    }
    std::printf("[measured] bouncing ball %s: height error %.3e m\n", to_string(GetParam()), dy);
    EXPECT_LT(dy, BOUNCE_HEIGHT_LIMIT.at(GetParam()));
    // At rest afterwards: on the ground, not moving.
    EXPECT_EQ(r.trajectory.samples.back().y[0], ground + r0);
    EXPECT_EQ(r.trajectory.samples.back().vy[0], 0.0);
}

INSTANTIATE_TEST_SUITE_P(Solvers, ClosedForm,
                         ::testing::Values(ReferenceSolver::cvode_adams, ReferenceSolver::gsl_rk8pd,
                                           ReferenceSolver::arkode_erk, ReferenceSolver::cvode_bdf),
                         [](const ::testing::TestParamInfo<ReferenceSolver>& p) { return std::string(to_string(p.param)); });

}  // namespace
}  // namespace eulerlab
