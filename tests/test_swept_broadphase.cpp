// The swept contact search skips obstacles by the grid's box and cells
// (sim/contacts.cpp, swept_candidates): every skipped obstacle must be one circle_toi
// rejects, so a world without the grid (every obstacle tested on every sweep) must give
// the same bits. Dense small obstacles (cells of a few metres), particles spawned among
// them moving in all directions, the book's shell tolerance and none, three integrators,
// float and double; a long step (many sweeps longer than a cell, which must fall back to
// every obstacle) and a short one (most sweeps inside a cell).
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
void expect_grid_changes_nothing(const std::string& preset, const std::string& integrator, const std::string& scalar,
                                 const std::string& dt) {
    const Scene scene = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/" + preset,
                                        {"run.collisions=\"swept\"", "run.response=\"impulse\"",
                                         "run.integrator=\"" + integrator + "\"", "run.scalar=\"" + scalar + "\"",
                                         "run.dt=" + dt, "obstacles.count=300", "obstacles.radius=3.0",
                                         "particles.count=150", "particles.spawn_min=[312.0, 110.0]",
                                         "particles.spawn_max=[712.0, 310.0]", "particles.velocity=[7.0, -4.0]",
                                         "wind.speed=30.0"});
    const Plan<T> plan = compile_plan<T>(scene);
    World<T> with = make_world(plan, true), without = make_world(plan, true);
    without.grid = nullptr;  // swept_contacts then tests every obstacle on every sweep
    const std::string what = preset + " " + integrator + " " + scalar + " dt " + dt;
    long long events = 0;
    for (int k = 0; k < 150; ++k) {
        step(with);
        step(without);
        ASSERT_TRUE(same_bits(with.state.x, without.state.x) && same_bits(with.state.y, without.state.y) &&
                    same_bits(with.state.vx, without.state.vx) && same_bits(with.state.vy, without.state.vy))
            << what << ": states differ after step " << k + 1;
    }
    ASSERT_EQ(with.events.size(), without.events.size()) << what;
    for (std::size_t e = 0; e < with.events.size(); ++e) {
        const ImpactEvent &a = with.events[e], &b = without.events[e];
        EXPECT_TRUE(a.t == b.t && a.id == b.id && a.kind == b.kind && a.target == b.target && a.vn_in == b.vn_in &&
                    a.vn_out == b.vn_out)
            << what << ": event " << e;
        events += a.kind == EventKind::obstacle;
    }
    // The scene must exercise the obstacles, so that the cells decide for many sweeps
    // ending at a contact (the count printed; the bound is about half the fewest measured).
    std::printf("%s: %lld obstacle impacts\n", what.c_str(), events);
    EXPECT_GT(events, 85) << what;
}

TEST(SweptBroadphase, GridGivesTheSameBitsAsEveryObstacleInDouble) {
    for (const char* dt : {"0.02", "0.1"})
        for (const char* preset : {"book-code.toml", "book-text.toml"})
            for (const char* integrator : {"symplectic", "heun", "rk4"})
                expect_grid_changes_nothing<double>(preset, integrator, "double", dt);
}

TEST(SweptBroadphase, GridGivesTheSameBitsAsEveryObstacleInFloat) {
    for (const char* dt : {"0.02", "0.1"})
        for (const char* preset : {"book-code.toml", "book-text.toml"})
            for (const char* integrator : {"symplectic", "heun", "rk4"})
                expect_grid_changes_nothing<float>(preset, integrator, "float", dt);
}

}  // namespace
}  // namespace eulerlab
