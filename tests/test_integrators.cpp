// Each integrator's discrete scheme under constant gravity, against the closed form of
// its own recurrence (exact up to rounding).
#include <gtest/gtest.h>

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

// Gravity alone makes the velocity update exact, so step doubling sees zero error and
// keeps the two half steps: semi-implicit Euler at h/2.
TEST(Integrators, AdaptiveWithoutErrorIsTwoHalfSteps) {
    const Plan<double> p = gravity_plan(IntegratorKind::adaptive);
    const World<double> w = advance(p, n);
    expect_symplectic(w, 2 * n, h / 2);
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
