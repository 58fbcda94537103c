// Each integrator's discrete scheme under constant gravity, against the closed form of
// its own recurrence (exact up to rounding).
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "reference/closed_forms.h"
#include "tests/sim_fixtures.h"

namespace eulerlab {
namespace {

using test::advance;
using test::one_particle;

constexpr double g = -9.8, h = 0.01, x0 = 10.0, y0 = 500.0, vx0 = 3.0, vy0 = 5.0;
constexpr long long n = 100;

Plan<double> gravity_plan(IntegratorKind k) {
    Scene s = one_particle({x0, y0}, {vx0, vy0}, h, double(n) * h);
    s.gravity = GravityDef{{0.0, g}};
    s.run.integrator = k;
    return compile_plan<double>(s);
}

// Relative agreement to a few hundred ulps over 100 steps of additions.
void expect_close(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * std::max(1.0, std::fabs(want))); }

// A contact step of the book's one-step impact force: the ground hit at v = (2, -1) m/s
// (e = 0.6, J = 1.6 N s, force J/h = 16 N). "drop" (the book): only the impact force
// acts; "keep": gravity and drag act beside it.
TEST(Integrators, ContactLoadsDropOrKeepTheOtherLoads) {
    const double step = 0.1, e = 0.6, vx = 2.0, vy = -1.0;
    const double k = 0.5 * 1.23 * (M_PI * 0.1 * 0.1) * 0.6, speed = std::hypot(vx, vy);
    for (ContactLoads loads : {ContactLoads::drop, ContactLoads::keep}) {
        Scene s = one_particle({10.0, 100.05}, {vx, vy}, step, step);
        s.gravity = GravityDef{{0.0, g}};
        s.drag = DragDef{};
        s.ground = GroundDef{100.0, e};
        s.run.integrator = IntegratorKind::book;
        s.run.contact_loads = loads;
        const World<double> w = advance(compile_plan<double>(s), 1);
        const double impact = -vy * (1.0 + e) / step;
        const bool keep = loads == ContactLoads::keep;
        const double fx = keep ? -k * speed * vx : 0.0;
        const double fy = impact + (keep ? g - k * speed * vy : 0.0);
        expect_close(w.state.vx[0], vx + fx * step);
        expect_close(w.state.vy[0], vy + fy * step);
        expect_close(w.state.y[0], 100.1 + w.state.vy[0] * step);  // snapped to G + r, then moved
    }
}

// Semi-implicit Euler: v_k = v0 + k g h and x_n = x0 + h Σ_{k=1..n} v_k
//   = x0 + n h v0 + g h² n(n+1)/2: the position runs ahead of the parabola by g h t/2.
void expect_symplectic(const World<double>& w, long long steps, double step) {
    const double nn = double(steps), t = nn * step;
    expect_close(w.state.vy[0], vy0 + nn * g * step);
    expect_close(w.state.y[0], y0 + t * vy0 + g * step * step * nn * (nn + 1.0) / 2.0);
    expect_close(w.state.x[0], x0 + t * vx0);
    EXPECT_EQ(w.state.vx[0], vx0);
}

TEST(Integrators, BookIsSemiImplicitEulerRecurrence) {
    const Plan<double> p = gravity_plan(IntegratorKind::book);
    expect_symplectic(advance(p, n), n, h);
}

TEST(Integrators, SymplecticRecurrence) {
    const Plan<double> p = gravity_plan(IntegratorKind::symplectic);
    expect_symplectic(advance(p, n), n, h);
}

// Explicit Euler moves with the old velocity: x_n = x0 + n h v0 + g h² n(n-1)/2,
// behind the parabola by g h t/2.
TEST(Integrators, ExplicitEulerRecurrence) {
    const Plan<double> p = gravity_plan(IntegratorKind::euler);
    const World<double> w = advance(p, n);
    const double nn = double(n), t = nn * h;
    expect_close(w.state.vy[0], vy0 + g * t);
    expect_close(w.state.y[0], y0 + t * vy0 + g * h * h * nn * (nn - 1.0) / 2.0);
}

// Heun and RK4 integrate a constant acceleration exactly: the parabola itself.
TEST(Integrators, HeunAndRk4AreExactForConstantAcceleration) {
    for (IntegratorKind k : {IntegratorKind::heun, IntegratorKind::rk4}) {
        const Plan<double> p = gravity_plan(k);
        const World<double> w = advance(p, n);
        const double t = double(n) * h;
        expect_close(w.state.vy[0], vy0 + g * t);
        expect_close(w.state.y[0], y0 + vy0 * t + 0.5 * g * t * t);
        expect_close(w.state.x[0], x0 + vx0 * t);
    }
}

// Without drag the implicit drag update and the drag-limited substeps are the book's
// scheme: one substep, nothing implicit to solve.
TEST(Integrators, ImplicitAndSubstepWithoutDragAreSymplectic) {
    for (IntegratorKind k : {IntegratorKind::implicit, IntegratorKind::substep}) {
        const Plan<double> p = gravity_plan(k);
        const World<double> w = advance(p, n);
        expect_symplectic(w, n, h);
        EXPECT_EQ(w.substeps, k == IntegratorKind::substep ? n : 0);
    }
}

// Gravity alone makes the velocity update exact; the position's step-doubling difference
// |g| h²/4 = 2.5e-4 m is within the default tolerance 1e-3 at h = 0.01 s, so every step is
// accepted and the two half steps kept: semi-implicit Euler at h/2.
TEST(Integrators, AdaptiveWithinToleranceIsTwoHalfSteps) {
    const Plan<double> p = gravity_plan(IntegratorKind::adaptive);
    const World<double> w = advance(p, n);
    expect_symplectic(w, 2 * n, h / 2);
}

// The error estimate sees the position: in free fall (velocity exact) a tighter atol must
// shrink the step and the position error. Semi-implicit Euler's global position error is
// first order in h and h ~ sqrt(atol), so 100x tighter should cut the error ~10x.
TEST(Integrators, AdaptiveFreeFallErrorFollowsTheTolerance) {
    auto run = [](double atol) {
        Scene s = one_particle({0.0, 1000.0}, {0.0, 0.0}, 0.1, 10.0);
        s.gravity = GravityDef{{0.0, g}};
        s.run.integrator = IntegratorKind::adaptive;
        s.run.adaptive_tolerance = atol;
        const Plan<double> p = compile_plan<double>(s);
        const World<double> w = advance(p, 100);
        return std::pair{std::fabs(w.state.y[0] - (1000.0 + 0.5 * g * 100.0)), w.substeps};
    };
    const auto [loose, loose_steps] = run(1e-3);
    const auto [tight, tight_steps] = run(1e-5);
    EXPECT_GT(tight_steps, 5 * loose_steps);
    EXPECT_LT(tight, loose / 5.0);
    EXPECT_GT(tight, loose / 20.0);
}

// One step size per particle: a particle's path does not depend on the others. A falling
// particle far above the ground gives the same bits alone and beside one that rests on
// the ground (which needs small steps).
TEST(Integrators, AdaptiveStepIsPerParticle) {
    Scene alone = one_particle({0.0, 1000.0}, {1.0, 0.0}, 0.1, 5.0);
    alone.gravity = GravityDef{{0.0, g}};
    alone.ground = GroundDef{100.0, 0.6};
    alone.run.integrator = IntegratorKind::adaptive;
    Scene both = alone;
    add_particle(both, {50.0, 100.1}, {0.0, 0.0});
    const World<double> a = advance(compile_plan<double>(alone), 50);
    const World<double> b = advance(compile_plan<double>(both), 50);
    EXPECT_EQ(a.state.x[0], b.state.x[0]);
    EXPECT_EQ(a.state.y[0], b.state.y[0]);
    EXPECT_EQ(a.state.vy[0], b.state.vy[0]);
    EXPECT_GT(b.substeps, a.substeps);  // the resting one took steps of its own
}

// The float path runs the same recurrence in float: compare with the double recurrence
// to float precision (a positive control that float really is float).
TEST(Integrators, FloatRecurrenceToFloatPrecision) {
    Scene s = one_particle({x0, y0}, {vx0, vy0}, h, double(n) * h);
    s.gravity = GravityDef{{0.0, g}};
    s.run.integrator = IntegratorKind::book;
    const Plan<float> pf = compile_plan<float>(s);
    const World<float> w = advance(pf, n);
    const double nn = double(n);
    const double want = y0 + nn * h * vy0 + g * h * h * nn * (nn + 1.0) / 2.0;
    EXPECT_NEAR(w.state.y[0], want, 1e-3);
    EXPECT_NE(double(w.state.y[0]), want);  // float rounding is visible at this size
}

}  // namespace
}  // namespace eulerlab

// The continuous solution within each scheme's order: a vertical fall from rest with
// quadratic drag, v = -vt tanh(g t/vt), y = y0 - (vt²/g) ln cosh(g t/vt) (closed form in
// reference/closed_forms.h). Halving dt must divide the error at t = 2 s by 2^p.
// Measured: log2 ratios 1.0002 (book, substep), 1.0010 (euler), 0.9990 (implicit) at
// dt = 0.01 s; 2.0015 (heun) at 0.01 s; 3.9702 (rk4) at 0.04 s, where its error is 4.9e-9 m
// (smaller dt would reach the rounding of y = 1000 m).
namespace eulerlab {
namespace {

double drag_fall_error(IntegratorKind k, double dt) {
    const double t_end = 2.0;
    Scene s = test::one_particle({0.0, 1000.0}, {0.0, 0.0}, dt, t_end);
    s.gravity = GravityDef{};
    s.drag = DragDef{};
    s.run.integrator = k;
    const Plan<double> plan = compile_plan<double>(s);
    const World<double> w = test::advance(plan, step_count(t_end, dt).value());
    const double kd = 0.5 * 1.23 * plan.props.area[0] * 0.6;
    const double vt = closed_form::terminal_speed(1.0, 9.8, kd);
    return std::fabs(w.state.y[0] - closed_form::drag_fall_position(1000.0, vt, 9.8, t_end));
}

double observed_order(IntegratorKind k, double dt) {
    return std::log2(drag_fall_error(k, dt) / drag_fall_error(k, dt / 2));
}

TEST(IntegratorOrder, FirstOrderSchemes) {
    for (IntegratorKind k : {IntegratorKind::book, IntegratorKind::symplectic, IntegratorKind::euler,
                             IntegratorKind::implicit, IntegratorKind::substep}) {
        EXPECT_NEAR(observed_order(k, 0.01), 1.0, 0.05) << to_string(k);
    }
}

TEST(IntegratorOrder, HeunIsSecondOrder) { EXPECT_NEAR(observed_order(IntegratorKind::heun, 0.01), 2.0, 0.05); }

TEST(IntegratorOrder, Rk4IsFourthOrder) { EXPECT_NEAR(observed_order(IntegratorKind::rk4, 0.04), 4.0, 0.1); }

}  // namespace
}  // namespace eulerlab
