// The split contact search skips obstacles by the grid's box and cells
// (sim/split_contacts.cpp, next_obstacle): every skipped obstacle must be one the exact
// loops reject, so a world without the grid (every obstacle looked at) must give the same
// bits. Dense small obstacles (many particles near many shells, cells of a few metres),
// particles spawned among them moving in all directions, the book's shell tolerance and
// none, three integrators, float and double.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "sim/plan.h"
#include "sim/scene_toml.h"
#include "sim/step.h"
#include "sim/world.h"

namespace eulerlab {
namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

template <class T>
void expect_grid_changes_nothing(const std::string& preset, const std::string& integrator, const std::string& scalar) {
    const Scene scene = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/" + preset,
                                        {"run.collisions=\"split\"", "run.response=\"impulse\"",
                                         "run.integrator=\"" + integrator + "\"", "run.scalar=\"" + scalar + "\"",
                                         "run.dt=0.02", "obstacles.count=300", "obstacles.radius=3.0",
                                         "particles.count=150", "particles.spawn_min=[312.0, 110.0]",
                                         "particles.spawn_max=[712.0, 310.0]", "particles.velocity=[7.0, -4.0]",
                                         "wind.speed=30.0"});
    const Plan<T> plan = compile_plan<T>(scene);
    World<T> with = make_world(plan, true), without = make_world(plan, true);
    without.grid = nullptr;  // split_step then looks at every obstacle in every loop
    long long events = 0;
    for (int k = 0; k < 150; ++k) {
        step(with);
        step(without);
        ASSERT_TRUE(same_bits(with.state.x, without.state.x) && same_bits(with.state.y, without.state.y) &&
                    same_bits(with.state.vx, without.state.vx) && same_bits(with.state.vy, without.state.vy))
            << preset << " " << integrator << " " << scalar << ": states differ after step " << k + 1;
    }
    ASSERT_EQ(with.events.size(), without.events.size());
    for (std::size_t e = 0; e < with.events.size(); ++e) {
        const ImpactEvent &a = with.events[e], &b = without.events[e];
        EXPECT_TRUE(a.t == b.t && a.id == b.id && a.kind == b.kind && a.target == b.target && a.vn_in == b.vn_in &&
                    a.vn_out == b.vn_out)
            << "event " << e;
        events += a.kind == EventKind::obstacle;
    }
    // The scene must exercise the obstacles: the grid's cells decide for many contacts
    // (measured: 181 to 184 obstacle impacts on book-text, more on book-code; half of it).
    std::printf("%s %s %s: %lld obstacle impacts\n", preset.c_str(), integrator.c_str(), scalar.c_str(), events);
    EXPECT_GT(events, 90) << preset << " " << integrator << " " << scalar;
}

TEST(SplitBroadphase, GridGivesTheSameBitsAsEveryObstacleInDouble) {
    for (const char* preset : {"book-code.toml", "book-text.toml"})
        for (const char* integrator : {"symplectic", "heun", "rk4"})
            expect_grid_changes_nothing<double>(preset, integrator, "double");
}

TEST(SplitBroadphase, GridGivesTheSameBitsAsEveryObstacleInFloat) {
    for (const char* preset : {"book-code.toml", "book-text.toml"})
        for (const char* integrator : {"symplectic", "heun", "rk4"})
            expect_grid_changes_nothing<float>(preset, integrator, "float");
}

}  // namespace
}  // namespace eulerlab
