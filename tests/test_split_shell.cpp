// Split contacts with an obstacle's overlap tolerance (the book code's contact shell,
// sim/split_contacts.h): closed forms of the shell law for a ball falling onto the top of
// an immovable obstacle (contact where the centre distance reaches R + r + tol, moved in
// to touching, the rebound; a rebound that stays in the shell turns inside it and comes
// to rest on the surface; one that leaves the shell meets it again on the way down), a
// particle inside the shell at the start, and split on a book-code scene against the
// reference, which solves the same shell law.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "reference/compare.h"
#include "reference/reference.h"
#include "sim/plan.h"
#include "sim/run.h"
#include "sim/scene_toml.h"
#include "sim/step.h"
#include "sim/world.h"

namespace eulerlab {
namespace {

constexpr double cx = 500.0, cy = 300.0, R = 20.0, r = 0.1, tol = 1.0, g = 9.8;
constexpr double rho = R + r;  // touching: |p - c| = R + r

Scene shell_scene(IntegratorKind k, Vec2d p0, Vec2d v0, double e, double dt, bool gravity) {
    Scene s = bare_scene("split shell");
    add_particle(s, p0, v0);
    if (gravity) s.gravity = GravityDef{};
    ObstacleDef o;
    o.center = {cx, cy};
    o.radius = R;
    o.mass = INFINITY;  // the impulse then has the nominal restitution e
    o.restitution = e;
    o.overlap_tolerance = tol;
    s.obstacle.push_back(o);
    s.run.integrator = k;
    s.run.collisions = CollisionMode::split;
    s.run.response = ResponseMode::impulse;
    s.run.dt = dt;
    s.run.t_end = 10.0;
    return s;
}

struct Dropped {
    World<double> w;
    double t = 0.0;  // s: the time the run reached
};

// Steps until t_stop (a whole number of steps of dt).
Dropped run_until(const Scene& s, double t_stop) {
    const Plan<double> p = compile_plan<double>(s);
    Dropped d{make_world(p, true)};
    const long long n = std::llround(t_stop / s.run.dt);
    for (long long k = 0; k < n; ++k) step(d.w);
    d.t = double(n) * s.run.dt;
    return d;
}

// Dropped from rest H above the shell, straight over the centre, gravity only: the
// centre distance is cy + rho + tol + H - g t²/2, so the shell is reached at
// t1 = sqrt(2 H / g) with speed g t1 (heun and rk4 follow the parabola exactly). The
// particle is then moved down by tol to touching and leaves at e g t1.
class SplitShell : public ::testing::TestWithParam<IntegratorKind> {};

constexpr double H = 10.0, dt = 0.01;
const double t1 = std::sqrt(2.0 * H / g), v1 = g * t1;

TEST_P(SplitShell, HeadOnContactOnTheShellThenMovedInToTouching) {
    constexpr double e = 0.6;
    const Scene s = shell_scene(GetParam(), {cx, cy + rho + tol + H}, {0.0, 0.0}, e, dt, true);
    // The end of the step in which the contact falls: from touching at t1 with e v1 up.
    const double t_end = std::ceil(t1 / dt) * dt, tau = t_end - t1, up = e * v1;
    const Dropped d = run_until(s, t_end);
    ASSERT_EQ(d.w.events.size(), 1u);
    const ImpactEvent& ev = d.w.events[0];
    EXPECT_NEAR(ev.t, t1, 1e-10);  // on the shell R + r + tol, not on the surface
    EXPECT_NEAR(ev.vn_in, -v1, 1e-9);
    EXPECT_NEAR(ev.vn_out, up, 1e-9);
    EXPECT_NEAR(d.w.state.y[0], cy + rho + up * tau - 0.5 * g * tau * tau, 1e-9);  // moved in to touching
    EXPECT_NEAR(d.w.state.vy[0], up - g * tau, 1e-9);
    EXPECT_EQ(d.w.state.x[0], cx);
}

// e = 0.6: the rebound (8.4 m/s) rises 3.6 m, out of the 1 m shell, and re-enters it on
// the way down where the height above touching is tol again: at t1 + (up + w)/g with
// speed w = sqrt(up² - 2 g tol); moved in by tol once more.
TEST_P(SplitShell, ReboundThatLeavesTheShellMeetsItAgainOnTheWayDown) {
    constexpr double e = 0.6;
    const double up = e * v1, w = std::sqrt(up * up - 2.0 * g * tol), t2 = t1 + (up + w) / g;
    const Dropped d = run_until(shell_scene(GetParam(), {cx, cy + rho + tol + H}, {0.0, 0.0}, e, dt, true),
                                std::ceil(t2 / dt) * dt);
    ASSERT_EQ(d.w.events.size(), 2u);
    EXPECT_NEAR(d.w.events[1].t, t2, 1e-9);
    EXPECT_NEAR(d.w.events[1].vn_in, -w, 1e-9);
    EXPECT_NEAR(d.w.events[1].vn_out, e * w, 1e-9);
    const double tau = d.t - t2;
    EXPECT_NEAR(d.w.state.y[0], cy + rho + e * w * tau - 0.5 * g * tau * tau, 1e-9);
}

// e = 0.2 (the book code's): the rebound (2.8 m/s) rises 0.4 m and turns at
// t1 + up/g inside the 1 m shell, moving towards the obstacle from then on: the book's
// s <= tol with v·n < 0. It is moved in to touching there with zero normal speed (a
// touch, no event) and rests on top for good.
TEST_P(SplitShell, ReboundThatStaysInTheShellTurnsAndRestsOnTheSurface) {
    constexpr double e = 0.2;
    const double up = e * v1, t_turn = t1 + up / g;
    const Scene s = shell_scene(GetParam(), {cx, cy + rho + tol + H}, {0.0, 0.0}, e, dt, true);
    const Dropped before = run_until(s, std::floor(t_turn / dt) * dt);
    ASSERT_EQ(before.w.events.size(), 1u);
    const double tau = before.t - t1;
    EXPECT_NEAR(before.w.state.y[0], cy + rho + up * tau - 0.5 * g * tau * tau, 1e-9);  // still rising
    const Dropped after = run_until(s, std::ceil(t_turn / dt) * dt + 1.0);
    EXPECT_EQ(after.w.events.size(), 1u);  // the turn is a touch, not an impact
    EXPECT_NEAR(after.w.state.y[0], cy + rho, 1e-9);
    EXPECT_EQ(after.w.state.x[0], cx);
    EXPECT_EQ(after.w.state.vx[0], 0.0);
    EXPECT_EQ(after.w.state.vy[0], 0.0);
}

INSTANTIATE_TEST_SUITE_P(ExactForConstantAcceleration, SplitShell,
                         ::testing::Values(IntegratorKind::heun, IntegratorKind::rk4),
                         [](const ::testing::TestParamInfo<IntegratorKind>& p) { return std::string(to_string(p.param)); });

// No forces. Inside the shell (0.5 m off the surface) moving in at 3 m/s: in contact at
// once, moved in to touching and sent back at e·3; moving out instead: no contact.
TEST(SplitShellStart, InsideTheShellApproachingIsAContactAtOnceAndReceding) {
    constexpr double e = 0.5, speed = 3.0;
    const double y0 = cy + rho + 0.5;
    const Dropped in = run_until(shell_scene(IntegratorKind::rk4, {cx, y0}, {0.0, -speed}, e, dt, false), dt);
    ASSERT_EQ(in.w.events.size(), 1u);
    EXPECT_EQ(in.w.events[0].t, 0.0);
    EXPECT_DOUBLE_EQ(in.w.events[0].vn_out, e * speed);
    EXPECT_NEAR(in.w.state.y[0], cy + rho + e * speed * dt, 1e-12);
    const Dropped out = run_until(shell_scene(IntegratorKind::rk4, {cx, y0}, {0.0, speed}, e, dt, false), 1.0);
    EXPECT_TRUE(out.w.events.empty());
    EXPECT_NEAR(out.w.state.y[0], y0 + speed * 1.0, 1e-9);
}

// A notch: two obstacles 40 m apart (their surfaces R + r = 20.1 m meet at
// (500, 300 + sqrt(20.1² - 20²))), a ball dropped off-centre into it, with the book
// code's 1 m tolerance and without. The first bounce sends it into the other obstacle
// (or its shell): both contacts are resolved at once on the corner, and the ball is held
// there (both surfaces push), at rest, with no further impacts. (Measured: 4 impacts with
// the shell, 23 without it, bounces across the notch that shrink; before split resolved
// the corner, the ball fell through the notch.)
TEST(SplitShellNotch, ABallDroppedIntoANotchIsHeldOnTheCorner) {
    for (const double shell : {tol, 0.0}) {
        Scene s = shell_scene(IntegratorKind::heun, {500.7, 330.0}, {0.0, 0.0}, 0.2, dt, true);
        s.obstacle[0].center = {480.0, 300.0};
        s.obstacle[0].overlap_tolerance = shell;
        ObstacleDef o = s.obstacle[0];
        o.center = {520.0, 300.0};
        s.obstacle.push_back(o);
        const Dropped d = run_until(s, 5.0);
        const double corner_y = 300.0 + std::sqrt(rho * rho - 20.0 * 20.0);
        EXPECT_NEAR(d.w.state.x[0], 500.0, 1e-9) << shell;
        EXPECT_NEAR(d.w.state.y[0], corner_y, 1e-9) << shell;
        EXPECT_EQ(d.w.state.vx[0], 0.0) << shell;
        EXPECT_EQ(d.w.state.vy[0], 0.0) << shell;
        ASSERT_FALSE(d.w.events.empty());
        EXPECT_LT(d.w.events.back().t, 3.0) << shell;  // nothing in the last 2 s
        std::printf("notch, tolerance %g m: %zu impacts, the last at %.4f s\n", shell, d.w.events.size(),
                    d.w.events.back().t);
        EXPECT_LE(d.w.events.size(), 40u) << shell;
    }
}

// The book code's preset (1 m tolerance), its first 30 particles over 30 s, double,
// against the reference (CVODE, rtol 1e-10) sampled every 0.1 s. Measured (this
// commit): heun at dt = 0.01 s max 0.54 m, rms 0.044 m; rk4 max 1.0 m, rms 0.10 m.
// While split met the surface R + r and ignored the shell: 79 m max, 6.9 m rms for both.
TEST(SplitShellBookCode, AgreesWithTheReferenceThatSolvesTheSameShell) {
    const std::string scene = std::string(EULERLAB_SCENES_DIR) + "/book-code.toml";
    const std::vector<std::string> common = {"particles.count=30", "run.collisions=\"split\"",
                                             "run.response=\"impulse\"", "run.scalar=\"double\"", "run.dt=0.01"};
    constexpr double sample = 0.1;
    std::vector<std::string> set = common;
    set.push_back("run.integrator=\"heun\"");
    const Plan<double> rp = compile_plan<double>(load_scene_file(scene, set));
    const Trajectory ref =
        integrate_reference(rp, uniform_sample_times(rp.run.t_end, sample), ReferenceOptions{}).trajectory;
    struct Expect {
        const char* integrator;
        double max_error, rms_error;  // m: bounds
    };
    for (const Expect x : {Expect{"heun", 1.6, 0.06}, Expect{"rk4", 3.3, 0.14}}) {
        set = common;
        set.push_back(std::string("run.integrator=\"") + x.integrator + "\"");
        const Plan<double> p = compile_plan<double>(load_scene_file(scene, set));
        RunOptions ro;
        ro.steps_per_sample = std::llround(sample / p.run.dt);
        Trajectory tr;
        ASSERT_FALSE(run_simulation<double>(p, ro, collect_into<double>(tr)).instability);
        const TrajectoryError err = compare_trajectories(tr, ref, p.world);
        std::printf("book-code split %s dt 0.01 s: max %.4g m, rms %.4g m\n", x.integrator, err.max_position_error,
                    err.rms_position_error);
        EXPECT_LT(err.max_position_error, x.max_error) << x.integrator;
        EXPECT_LT(err.rms_position_error, x.rms_error) << x.integrator;
    }
}

}  // namespace
}  // namespace eulerlab
