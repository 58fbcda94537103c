// The hard cases of DESIGN.md §5: the book's scheme is measured (it may misbehave; the
// studies say how), the stable options must stay finite, bounded and non-penetrating.
#include <gtest/gtest.h>

#include "sim/drag_scale.h"
#include "sim/scene_toml.h"
#include "sim/stability.h"
#include "tests/sim_fixtures.h"

namespace eulerlab {
namespace {

constexpr double G = 100.0, r = 0.1, g = 9.8;

Scene on_the_ground(IntegratorKind k, ResponseMode resp, double e, double y0) {
    Scene s = test::one_particle({50.0, y0}, {0.0, 0.0}, 0.1, 1.0);
    s.gravity = GravityDef{};
    s.ground = GroundDef{G, e};
    s.run.integrator = k;
    s.run.response = resp;
    return s;
}

// A particle resting on the ground for 10^6 steps in float: the one-step contact makes
// it hop by about g·dt² every few steps; it must neither sink nor climb nor drift.
// Measured (dt = 0.1 s): y - (G + r) in [-0.1176, 0.0823] m (book, force) and
// [-0.0980, -0.0392] m (symplectic, impulse); bounds -1.5 g dt² and +1.0 g dt².
TEST(HardCases, RestingContactForAMillionSteps) {
    for (auto [k, resp] : {std::pair{IntegratorKind::book, ResponseMode::force},
                           std::pair{IntegratorKind::symplectic, ResponseMode::impulse}}) {
        const Plan<float> plan = compile_plan<float>(on_the_ground(k, resp, 0.6, G + r));
        World<float> w = make_world(plan, false);
        double lo = 0.0, hi = 0.0;
        for (int i = 0; i < 1000000; ++i) {
            step(w);
            const double dy = double(w.state.y[0]) - (G + r);
            lo = std::min(lo, dy);
            hi = std::max(hi, dy);
        }
        EXPECT_GE(lo, -1.5 * g * 0.01) << to_string(k);
        EXPECT_LE(hi, 1.0 * g * 0.01) << to_string(k);
        EXPECT_EQ(w.state.x[0], 50.0f) << to_string(k);  // no sideways drift without wind
        EXPECT_FALSE(find_instability(w).has_value());
    }
}

double apex_after_bounces(const Scene& s, std::size_t bounces) {
    const Plan<double> plan = compile_plan<double>(s);
    World<double> w = make_world(plan, true);
    double apex = 0.0;
    while (w.events.size() < bounces) {
        step(w);
        if (w.events.size() + 10 > bounces) apex = std::max(apex, w.state.y[0]);
    }
    return apex;
}

// e = 1 for thousands of bounces, dropped from 110 m (9.9 m above the contact line).
// Measured: the book's one-step force lifts the apex to 113.428 m within the first
// bounces and then holds it; swept impulses keep 110.0000 m; the discrete impulse loses
// the step's gravity impulse at every bounce and comes to rest (apex 100.1 m).
TEST(HardCases, ElasticBouncesStayBounded) {
    Scene s = on_the_ground(IntegratorKind::book, ResponseMode::force, 1.0, 110.0);
    const double book_100 = apex_after_bounces(s, 100), book_2000 = apex_after_bounces(s, 2000);
    EXPECT_LT(book_2000, 110.0 + 5.0);
    EXPECT_NEAR(book_2000, book_100, 1e-6);  // bounded, not growing
    s.run.integrator = IntegratorKind::symplectic;
    s.run.response = ResponseMode::impulse;
    s.run.collisions = CollisionMode::swept;
    EXPECT_NEAR(apex_after_bounces(s, 2000), 110.0, 1e-6);
    s.run.collisions = CollisionMode::discrete;
    EXPECT_LT(apex_after_bounces(s, 100), G + r + 1.0);  // positive control: it does dissipate
}

double max_penetration(const Plan<double>& plan, const World<double>& w) {
    double depth = 0.0;
    for (std::size_t i = 0; i < w.state.size(); ++i) {
        for (std::size_t k = 0; k < plan.obstacles.size(); ++k) {
            const double d = std::hypot(w.state.x[i] - plan.obstacles.cx[k], w.state.y[i] - plan.obstacles.cy[k]);
            depth = std::max(depth, plan.obstacles.radius[k] + plan.props.radius[i] - d);
        }
        if (plan.ground) depth = std::max(depth, plan.ground->y + plan.props.radius[i] - w.state.y[i]);
    }
    return depth;
}

struct HardRun {
    double depth = 0.0;
    std::size_t events = 0;
    bool unstable = false;
};

HardRun run_hard_case(const std::string& name, CollisionMode mode) {
    Scene s = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/" + name + ".toml");
    s.run.collisions = mode;
    if (mode != CollisionMode::discrete) {
        s.run.integrator = mode == CollisionMode::split ? IntegratorKind::rk4 : IntegratorKind::symplectic;
        s.run.response = ResponseMode::impulse;
    }
    const Plan<double> plan = compile_plan<double>(s);
    World<double> w = make_world(plan, true);
    HardRun out;
    const long long n = step_count(s.run.t_end, s.run.dt).value();
    for (long long k = 0; k < n; ++k) {
        step(w);
        out.depth = std::max(out.depth, max_penetration(plan, w));
        out.unstable |= find_instability(w).has_value();
    }
    out.events = w.events.size();
    return out;
}

// Wedged between two overlapping obstacles (several contacts in one step): swept stays
// out of both at every step; the book's discrete test lets it sink (measured 1.2 m).
TEST(HardCases, WedgedBetweenObstacles) {
    const HardRun swept = run_hard_case("wedged", CollisionMode::swept);
    EXPECT_FALSE(swept.unstable);
    EXPECT_LE(swept.depth, 1e-9);
    EXPECT_GT(swept.events, 0u);
    const HardRun split = run_hard_case("wedged", CollisionMode::split);
    EXPECT_FALSE(split.unstable);
    EXPECT_LE(split.depth, 1e-9);
    EXPECT_GT(split.events, 0u);
    const HardRun book = run_hard_case("wedged", CollisionMode::discrete);
    EXPECT_FALSE(book.unstable);
    EXPECT_GT(book.depth, 0.1);
}

// Grazing passes at 1 cm inside, tangent and 1 cm outside an obstacle at 50 m/s: the
// discrete test never responds (its one overlapping sample has v·n = 0); swept finds
// the inside pass, and the tangent pass touches with v·n = 0, which is no impact.
TEST(HardCases, GrazingContacts) {
    const HardRun swept = run_hard_case("grazing", CollisionMode::swept);
    EXPECT_FALSE(swept.unstable);
    EXPECT_LE(swept.depth, 1e-9);
    EXPECT_EQ(swept.events, 1u);
    const HardRun split = run_hard_case("grazing", CollisionMode::split);  // rk4 on the same straight paths
    EXPECT_LE(split.depth, 1e-9);
    EXPECT_EQ(split.events, 1u);
    const HardRun book = run_hard_case("grazing", CollisionMode::discrete);
    EXPECT_EQ(book.events, 0u);
    EXPECT_NEAR(book.depth, 0.01, 1e-6);  // the inside pass crosses 1 cm deep
}

TEST(HardCases, FastParticleAgainstSmallObstacle) {
    EXPECT_EQ(run_hard_case("fast-small-obstacle", CollisionMode::discrete).events, 0u);  // tunnels
    for (CollisionMode m : {CollisionMode::swept, CollisionMode::split}) {
        const HardRun r = run_hard_case("fast-small-obstacle", m);
        EXPECT_EQ(r.events, 1u) << to_string(m);
        EXPECT_LE(r.depth, 1e-9) << to_string(m);
    }
}

TEST(HardCases, SpawnedInsideAnObstacleStaysFinite) {
    for (CollisionMode m : {CollisionMode::discrete, CollisionMode::swept, CollisionMode::split})
        EXPECT_FALSE(run_hard_case("spawned-inside", m).unstable);
}

// Smoke (1 g, r = 5 cm) in the book's wind at very large steps: the implicit drag update
// is stable at any dt and never overshoots the equilibrium speed.
TEST(HardCases, ImplicitDragAtVeryLargeSteps) {
    for (double dt : {0.1, 1.0, 10.0}) {
        Scene s = test::one_particle({0, 1e4}, {20.0, 0.0}, dt, 100.0 * dt);
        s.particle[0].mass = 0.001;
        s.particle[0].radius = 0.05;
        s.gravity = GravityDef{};
        s.drag = DragDef{};
        s.wind = WindDef{};
        s.run.integrator = IntegratorKind::implicit;
        const Plan<double> plan = compile_plan<double>(s);
        const double v_eq = equilibrium_speed(plan, aero_drag(plan), 0);
        World<double> w = make_world(plan, false);
        for (int k = 0; k < 100; ++k) {
            const double before = std::hypot(w.state.vx[0], w.state.vy[0]);
            step(w);
            const double speed = std::hypot(w.state.vx[0], w.state.vy[0]);
            ASSERT_LE(speed, std::max(before, v_eq) * (1.0 + 1e-12)) << "dt " << dt << " step " << k;
        }
        EXPECT_NEAR(std::hypot(w.state.vx[0], w.state.vy[0]), v_eq, 1e-6 * v_eq) << "dt " << dt;
    }
}

}  // namespace
}  // namespace eulerlab
