// Drag and wind against the formulas of the chapter, and the force stages a plan builds.
#include <gtest/gtest.h>

#include "sim/force_stages.h"
#include "sim/forces.h"
#include "tests/sim_fixtures.h"

namespace eulerlab {
namespace {

constexpr double rho = 1.23, cd = 0.6, r = 0.1, pi = 3.14159265358979323846;
const double A = pi * r * r;

TEST(Forces, StillAirDragIsHalfRhoV2ACdAgainstTheMotion) {
    double fx, fy;
    drag_force(3.0, -4.0, 0.5 * rho, A, cd, fx, fy);
    const double mag = 0.5 * rho * 25.0 * A * cd;  // |v| = 5 m/s
    EXPECT_NEAR(fx, -3.0 / 5.0 * mag, 1e-15);
    EXPECT_NEAR(fy, 4.0 / 5.0 * mag, 1e-15);
    EXPECT_NEAR(std::hypot(fx, fy), mag, 1e-15);
}

TEST(Forces, ZeroVelocityGivesZeroDragNotNaN) {
    for (double v : {0.0, -0.0}) {
        double fx = 1, fy = 1;
        drag_force(v, v, 0.5 * rho, A, cd, fx, fy);
        EXPECT_EQ(fx, 0.0);
        EXPECT_EQ(fy, 0.0);
    }
    float gx = 1, gy = 1;
    drag_force(0.0f, 0.0f, 0.615f, float(A), 0.6f, gx, gy);
    EXPECT_EQ(gx, 0.0f);
    EXPECT_EQ(gy, 0.0f);
}

// One step of semi-implicit Euler with gravity, drag and the book's wind:
// v1 = v0 + dt (m g + F_drag(v0) + F_wind)/m, with F_wind = ½ρW²ACd along +x whatever v.
TEST(Forces, OneStepWithDragAndBookWind) {
    const double dt = 0.1, W = 10.0;
    Scene s = test::one_particle({100, 500}, {2.0, -7.0}, dt, 1.0);
    s.gravity = GravityDef{};
    s.drag = DragDef{rho, cd};
    s.wind = WindDef{W, {1.0, 0.0}, WindModel::book};
    s.run.integrator = IntegratorKind::symplectic;
    const World<double> w = test::advance(compile_plan<double>(s), 1);
    const double speed = std::hypot(2.0, -7.0), drag = 0.5 * rho * speed * speed * A * cd;
    const double wind = 0.5 * rho * W * W * A * cd;
    EXPECT_NEAR(w.state.vx[0], 2.0 + dt * (-2.0 / speed * drag + wind), 1e-14);
    EXPECT_NEAR(w.state.vy[0], -7.0 + dt * (-9.8 + 7.0 / speed * drag), 1e-14);
    EXPECT_NEAR(wind, 1.1592, 1e-4);  // the chapter's 10 m/s wind on a 0.1 m ball, N
}

// Relative wind is drag on v - w: no force on a particle moving with the air, and the
// book's wind force on a particle at rest.
TEST(Forces, RelativeWindIsDragOnTheRelativeVelocity) {
    const double dt = 0.1, W = 10.0;
    const double c = std::sqrt(0.5);
    for (Vec2d v : {Vec2d{W * c, W * c}, Vec2d{0.0, 0.0}}) {
        Scene s = test::one_particle({100, 500}, v, dt, 1.0);
        s.wind = WindDef{W, {1.0, 1.0}, WindModel::relative};  // normalised by the plan
        s.run.integrator = IntegratorKind::symplectic;
        const World<double> w = test::advance(compile_plan<double>(s), 1);
        const double f = v.x == 0.0 ? 0.5 * rho * W * W * A * cd : 0.0;  // N, m = 1 kg
        EXPECT_NEAR(w.state.vx[0], v.x + dt * f * c, 1e-14);
        EXPECT_NEAR(w.state.vy[0], v.y + dt * f * c, 1e-14);
    }
}

// Only the effects a scene calls for: one stage per present force, none for absent ones.
TEST(Forces, PipelineHoldsOnlyThePresentEffects) {
    Scene s = test::one_particle({0, 0}, {0, 0}, 0.1, 1.0);
    auto stages = [&](bool aero) { return build_force_pipeline(compile_plan<double>(s), aero).stages.size(); };
    EXPECT_EQ(stages(true), 1u);  // nothing: a zero force
    s.gravity = GravityDef{};
    EXPECT_EQ(stages(true), 1u);  // weight
    s.drag = DragDef{};
    EXPECT_EQ(stages(true), 2u);
    EXPECT_EQ(stages(false), 1u);  // the implicit update solves drag itself
    s.wind = WindDef{};
    EXPECT_EQ(stages(true), 3u);
    s.wind->model = WindModel::relative;  // replaces still-air drag
    EXPECT_EQ(stages(true), 2u);
    EXPECT_EQ(stages(false), 1u);
}

}  // namespace
}  // namespace eulerlab
