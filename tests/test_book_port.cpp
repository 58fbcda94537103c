// The fast path against the literal port of the chapter: the same numbers in the same
// arithmetic, step by step, on both presets.
#include <gtest/gtest.h>

#include <cstring>

#include "sim/book_port.h"
#include "sim/scene_toml.h"
#include "tests/sim_fixtures.h"

namespace eulerlab {
namespace {

template <class T>
bool same_bits(T a, T b) { return std::memcmp(&a, &b, sizeof(T)) == 0 || (a == b); }

template <class T>
void expect_identical_runs(const std::string& preset, int steps) {
    const Scene scene = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/" + preset);
    const Plan<T> plan = compile_plan<T>(scene);
    ASSERT_EQ(plan.run.integrator, IntegratorKind::book);
    ASSERT_EQ(plan.response, ResponseMode::force);
    book::Simulation<T> port = book::make_simulation(plan);
    World<T> fast = make_world(plan, false);
    long long contacts = 0;
    for (int k = 1; k <= steps; ++k) {
        port.UpdateSimulation();
        step(fast);
        for (const auto& u : port.Units) contacts += u.bCollision;
        const State<T> ref = book::units_state(port);
        for (std::size_t i = 0; i < ref.size(); ++i) {
            const bool same = same_bits(ref.x[i], fast.state.x[i]) && same_bits(ref.y[i], fast.state.y[i]) &&
                              same_bits(ref.vx[i], fast.state.vx[i]) && same_bits(ref.vy[i], fast.state.vy[i]);
            ASSERT_TRUE(same) << preset << " step " << k << " particle " << i << ": port (" << ref.x[i] << ", "
                              << ref.y[i] << ", " << ref.vx[i] << ", " << ref.vy[i] << ") fast ("
                              << fast.state.x[i] << ", " << fast.state.y[i] << ", " << fast.state.vx[i] << ", "
                              << fast.state.vy[i] << ")";
        }
    }
    // The comparison covered impacts, not only free fall.
    EXPECT_GT(contacts, 1000) << preset;
}

TEST(BookPort, FastPathMatchesPortBookTextFloat) { expect_identical_runs<float>("book-text.toml", 300); }
TEST(BookPort, FastPathMatchesPortBookCodeFloat) { expect_identical_runs<float>("book-code.toml", 300); }
TEST(BookPort, FastPathMatchesPortBookTextDouble) { expect_identical_runs<double>("book-text.toml", 300); }
TEST(BookPort, FastPathMatchesPortBookCodeDouble) { expect_identical_runs<double>("book-code.toml", 300); }

// The ground snap's x "interpolation": a particle resting exactly on the contact line
// has previous y = current y, which is the listing's 0/0. It must stay finite.
TEST(BookPort, GroundInterpolationZeroOverZeroIsGuarded) {
    Scene s = test::one_particle({50.0, 100.1}, {0.0, -1.0}, 0.1, 1.0);
    s.gravity = GravityDef{};
    s.ground = GroundDef{100.0, 0.6};
    s.run.integrator = IntegratorKind::book;
    const Plan<float> plan = compile_plan<float>(s);
    book::Simulation<float> port = book::make_simulation(plan);
    World<float> fast = make_world(plan, false);
    ASSERT_EQ(fast.py[0], fast.state.y[0]);  // previous y on the contact line: 0/0 case
    for (int k = 0; k < 50; ++k) {
        port.UpdateSimulation();
        step(fast);
        ASSERT_TRUE(std::isfinite(fast.state.x[0]));
        ASSERT_EQ(port.Units[0].vPosition.x, fast.state.x[0]);
        ASSERT_EQ(port.Units[0].vPosition.y, fast.state.y[0]);
    }
    EXPECT_EQ(fast.state.x[0], 50.0f);
}

}  // namespace
}  // namespace eulerlab
