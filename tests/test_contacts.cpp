// Impacts against the impulse law worked by hand, for both responses; several contacts
// in one step; wrap-around; swept collisions where the discrete test tunnels.
#include <gtest/gtest.h>

#include "sim/contacts.h"
#include "tests/sim_fixtures.h"

namespace eulerlab {
namespace {

using test::advance;
using test::one_particle;

constexpr double G = 100.0, r = 0.1, dt = 0.1, e = 0.6;

Scene ground_drop(ResponseMode resp, IntegratorKind k) {
    // Already overlapping the contact line by 1 cm and falling at 5 m/s.
    Scene s = one_particle({50.0, G + r - 0.01}, {1.0, -5.0}, dt, 1.0);
    s.gravity = GravityDef{};
    s.ground = GroundDef{G, e};
    s.run.integrator = k;
    s.run.response = resp;
    return s;
}

// J = -(v·n)(e+1)m = 5·1.6·1 = 8 N s. Force response: F = J/dt = 80 N for one step and
// no gravity, so vy = -5 + 80·0.1 = 3 = e·5; y starts on the contact line.
TEST(Contacts, GroundImpactForceResponseByHand) {
    const Plan<double> p = compile_plan<double>(ground_drop(ResponseMode::force, IntegratorKind::book));
    const World<double> w = advance(p, 1, true);
    EXPECT_NEAR(w.state.vy[0], 3.0, 1e-12);
    EXPECT_EQ(w.state.vx[0], 1.0);
    EXPECT_NEAR(w.state.y[0], G + r + 3.0 * dt, 1e-12);
    EXPECT_NEAR(w.state.x[0], 50.0 + 1.0 * dt, 1e-12);
    ASSERT_EQ(w.events.size(), 1u);
    EXPECT_EQ(w.events[0].kind, EventKind::ground);
    EXPECT_EQ(w.events[0].vn_in, -5.0);
    EXPECT_NEAR(w.events[0].vn_out, 3.0, 1e-12);  // measured after the step
}

// Impulse response: vy jumps to 3 at once, then the step's gravity acts: 3 - 0.98.
TEST(Contacts, GroundImpactImpulseResponseByHand) {
    const Plan<double> p = compile_plan<double>(ground_drop(ResponseMode::impulse, IntegratorKind::symplectic));
    const World<double> w = advance(p, 1, true);
    EXPECT_NEAR(w.state.vy[0], 3.0 - 9.8 * dt, 1e-12);
    EXPECT_NEAR(w.state.y[0], G + r + (3.0 - 9.8 * dt) * dt, 1e-12);
    ASSERT_EQ(w.events.size(), 1u);
    EXPECT_NEAR(w.events[0].vn_out, 3.0, 1e-12);  // just after the jump
}

// A particle leaving the ground (v·n > 0) while touching it gets no second impact.
TEST(Contacts, NoImpactWhenMovingAway) {
    Scene s = ground_drop(ResponseMode::force, IntegratorKind::book);
    s.particle[0].velocity = {0.0, 2.0};
    const World<double> w = advance(compile_plan<double>(s), 1, true);
    EXPECT_TRUE(w.events.empty());
    EXPECT_NEAR(w.state.vy[0], 2.0 - 9.8 * dt, 1e-12);
}

// Obstacle at the origin side: particle approaching at 45°, overlapping by s = -0.05.
// n = (p - c)/|p - c|, vn = v·n, J = -vn(e+1)/(1/m + 1/M), normal velocity after = vn + J/m.
Scene obstacle_hit(ResponseMode resp, double M) {
    const double R = 2.0, d = R + r - 0.05, c = std::sqrt(0.5);
    Scene s = one_particle({200.0 + d * c, 300.0 + d * c}, {-4.0, -2.0}, dt, 1.0);
    s.run.integrator = IntegratorKind::book;
    s.run.response = resp;
    ObstacleDef o;
    o.center = {200.0, 300.0};
    o.radius = R;
    o.mass = M;
    o.restitution = e;
    s.obstacle.push_back(o);
    return s;
}

TEST(Contacts, ObstacleImpactBothResponsesByHand) {
    const double c = std::sqrt(0.5), vn = (-4.0 - 2.0) * c, vt = (-4.0 + 2.0) * c;  // tangent (-c, c)... see below
    for (double M : {100.0, double(INFINITY)}) {
        const double J = -vn * (e + 1.0) / (1.0 + 1.0 / M);
        const double vn_after = vn + J;  // m = 1
        for (ResponseMode resp : {ResponseMode::force, ResponseMode::impulse}) {
            const World<double> w = advance(compile_plan<double>(obstacle_hit(resp, M)), 1, true);
            // No other forces: both responses give the same velocity after one step.
            const double got_n = (w.state.vx[0] + w.state.vy[0]) * c;
            const double got_t = (w.state.vx[0] - w.state.vy[0]) * c;
            EXPECT_NEAR(got_n, vn_after, 1e-12);
            EXPECT_NEAR(got_t, (-4.0 + 2.0) * c, 1e-12);  // tangential part untouched
            (void)vt;
            // Pushed back to touching, then moved one step.
            const double sep = std::hypot(w.state.x[0] - w.state.vx[0] * dt - 200.0,
                                          w.state.y[0] - w.state.vy[0] * dt - 300.0);
            EXPECT_NEAR(sep, 2.0 + r, 1e-12);
            ASSERT_EQ(w.events.size(), 1u);
            EXPECT_EQ(w.events[0].target, 0);
        }
        // Finite obstacle mass: the impulse is that of a collision with a body of mass M
        // that then never moves, so the rebound ratio is (1+e)/(1+m/M) - 1 < e (DESIGN §1).
        if (std::isfinite(M)) EXPECT_NEAR(-vn_after / vn, (1.0 + e) / (1.0 + 1.0 / M) - 1.0, 1e-15);
        else EXPECT_NEAR(-vn_after / vn, e, 1e-15);
    }
}

// Several contacts in one step: a particle falling into the gap between two obstacles
// that it touches on both sides, and the ground. The impulses add up.
TEST(Contacts, SeveralContactsInOneStepAddUp) {
    Scene s = one_particle({0.0, G + r}, {0.0, -3.0}, dt, 1.0);
    s.run.integrator = IntegratorKind::book;
    s.run.response = ResponseMode::impulse;
    s.ground = GroundDef{G, e};
    // Overlapping by a micrometre: the first contact's push moves the particle by that
    // much, which breaks the symmetry of the second contact only at the 1e-6 level.
    const double R = 1.0, off = (R + r) * std::sqrt(0.5) * (1.0 - 1e-6);
    for (double sx : {-1.0, 1.0}) {
        ObstacleDef o;
        o.center = {sx * off, G + r + off};
        o.radius = R;
        o.mass = INFINITY;
        o.restitution = e;
        s.obstacle.push_back(o);
    }
    const Plan<double> plan = compile_plan<double>(s);
    World<double> w = make_world(plan, true);
    discrete_contacts(w, 0.0, dt, dt, false);
    // Ground: +3·1.6 = 4.8; each obstacle above pushes down-and-out... the particle moves
    // down, away from the obstacles above it, so only the ground responds.
    EXPECT_NEAR(w.state.vy[0], -3.0 + 4.8, 1e-12);
    EXPECT_EQ(w.events.size(), 1u);

    // Now moving up into both obstacles: two contacts, symmetric, x impulses cancel.
    w = make_world(plan, true);
    w.state.vy[0] = 3.0;
    discrete_contacts(w, 0.0, dt, dt, false);
    ASSERT_EQ(w.events.size(), 2u);
    const double c = std::sqrt(0.5), vn = -3.0 * c;  // v·n for n = (±c, -c)
    const double J = -vn * (e + 1.0);
    EXPECT_NEAR(w.state.vx[0], 0.0, 1e-5);
    EXPECT_NEAR(w.state.vy[0], 3.0 - 2.0 * J * c, 1e-5);
    EXPECT_LT(w.state.vy[0], 0.0);  // sent back down
}

TEST(Contacts, WrapResetsToTheOppositeEdge) {
    Scene s = one_particle({1023.95, 767.95}, {1.0, 1.0}, dt, 1.0);
    s.world.wrap_x = true;
    s.world.wrap_y = true;
    World<double> w = advance(compile_plan<double>(s), 1, true);
    EXPECT_EQ(w.state.x[0], 0.0);
    EXPECT_EQ(w.state.y[0], 0.0);
    EXPECT_EQ(w.events.size(), 2u);
    s.particle[0].position = {0.05, 0.05};
    s.particle[0].velocity = {-1.0, -1.0};
    w = advance(compile_plan<double>(s), 1, false);
    EXPECT_EQ(w.state.x[0], 1024.0);
    EXPECT_EQ(w.state.y[0], 768.0);
    s.world.wrap_y = false;
    w = advance(compile_plan<double>(s), 1, false);
    EXPECT_EQ(w.state.x[0], 1024.0);
    EXPECT_NEAR(w.state.y[0], -0.05, 1e-12);
}

// A fast particle against a small obstacle: the step (50 m) is longer than the
// obstacle's diameter plus the particle's (2.2 m), so the discrete test never sees an
// overlap (positive control: it must tunnel), while the swept test finds the impact.
Scene fast_at_small_obstacle(CollisionMode mode) {
    Scene s = one_particle({0.0, 0.0}, {500.0, 0.0}, dt, 0.5);
    s.run.integrator = IntegratorKind::symplectic;
    s.run.collisions = mode;
    s.run.response = ResponseMode::impulse;
    ObstacleDef o;
    o.center = {120.0, 0.3};  // impact parameter 0.3 m < R + r
    o.radius = 1.0;
    o.mass = INFINITY;
    o.restitution = e;
    s.obstacle.push_back(o);
    return s;
}

TEST(Contacts, DiscreteTunnelsThroughSmallObstacle) {
    const World<double> w = advance(compile_plan<double>(fast_at_small_obstacle(CollisionMode::discrete)), 5, true);
    EXPECT_TRUE(w.events.empty());
    EXPECT_NEAR(w.state.x[0], 250.0, 1e-9);  // straight through
}

TEST(Contacts, SweptFindsTheImpactThatDiscreteMisses) {
    const World<double> w = advance(compile_plan<double>(fast_at_small_obstacle(CollisionMode::swept)), 5, true);
    ASSERT_EQ(w.events.size(), 1u);
    EXPECT_EQ(w.events[0].kind, EventKind::obstacle);
    // First touch where |p - c| = 1.1: x = 120 - sqrt(1.1² - 0.3²), at t = x/500.
    const double xc = 120.0 - std::sqrt(1.1 * 1.1 - 0.3 * 0.3);
    EXPECT_NEAR(w.events[0].t, xc / 500.0, 1e-12);
    EXPECT_LT(w.state.vx[0], 0.0);   // bounced back
    EXPECT_LT(w.state.x[0], xc);
    EXPECT_NEAR(w.events[0].vn_out / w.events[0].vn_in, -e, 1e-12);
}

// Swept never lets a particle through the ground, at any speed.
TEST(Contacts, SweptGroundAtAnySpeed) {
    for (double speed : {1.0, 1e2, 1e4, 1e6}) {
        Scene s = one_particle({0.0, G + 10.0}, {0.0, -speed}, dt, 1.0);
        s.gravity = GravityDef{};
        s.ground = GroundDef{G, e};
        s.run.integrator = IntegratorKind::symplectic;
        s.run.collisions = CollisionMode::swept;
        s.run.response = ResponseMode::impulse;
        const Plan<double> p = compile_plan<double>(s);
        World<double> w = make_world(p, false);
        for (int k = 0; k < 10; ++k) {
            step(w);
            ASSERT_GE(w.state.y[0], G + r - 1e-9) << "speed " << speed << " step " << k;
        }
    }
}

}  // namespace
}  // namespace eulerlab
