// The swept and split contact searches skip obstacles by the grid's box and cells
// (sim/contacts.cpp, swept_candidates; sim/split_contacts.cpp, next_obstacle): every
// skipped obstacle must be one the exact test rejects, so a world without the grid
// (every obstacle tested) must give the same bits. Dense small obstacles (cells of a few
// metres), particles spawned among them moving in all directions, the book's shell
// tolerance and none, three integrators, float and double; for swept also a long step
// (many sweeps longer than a cell, which must fall back to every obstacle) beside a
// short one (most sweeps inside a cell).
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

// min_impacts: the scene must exercise the obstacles, so that the cells decide for many
// contacts (the count is printed; each bound is about half the fewest measured: split
// 181 on book-text, swept 171).
template <class T>
void expect_grid_changes_nothing(const std::string& collisions, const std::string& preset,
                                 const std::string& integrator, const std::string& scalar, const std::string& dt,
                                 long long min_impacts) {
    const Scene scene = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/" + preset,
                                        {"run.collisions=\"" + collisions + "\"", "run.response=\"impulse\"",
                                         "run.integrator=\"" + integrator + "\"", "run.scalar=\"" + scalar + "\"",
                                         "run.dt=" + dt, "obstacles.count=300", "obstacles.radius=3.0",
                                         "particles.count=150", "particles.spawn_min=[312.0, 110.0]",
                                         "particles.spawn_max=[712.0, 310.0]", "particles.velocity=[7.0, -4.0]",
                                         "wind.speed=30.0"});
    const Plan<T> plan = compile_plan<T>(scene);
    World<T> with = make_world(plan, true), without = make_world(plan, true);
    without.grid = nullptr;  // the contact search then tests every obstacle
    const std::string what = collisions + " " + preset + " " + integrator + " " + scalar + " dt " + dt;
    for (int k = 0; k < 150; ++k) {
        step(with);
        step(without);
        ASSERT_TRUE(same_bits(with.state.x, without.state.x) && same_bits(with.state.y, without.state.y) &&
                    same_bits(with.state.vx, without.state.vx) && same_bits(with.state.vy, without.state.vy))
            << what << ": states differ after step " << k + 1;
    }
    ASSERT_EQ(with.events.size(), without.events.size()) << what;
    long long impacts = 0;
    for (std::size_t e = 0; e < with.events.size(); ++e) {
        const ImpactEvent &a = with.events[e], &b = without.events[e];
        EXPECT_TRUE(a.t == b.t && a.id == b.id && a.kind == b.kind && a.target == b.target && a.vn_in == b.vn_in &&
                    a.vn_out == b.vn_out)
            << what << ": event " << e;
        impacts += a.kind == EventKind::obstacle;
    }
    std::printf("%s: %lld obstacle impacts\n", what.c_str(), impacts);
    EXPECT_GT(impacts, min_impacts) << what;
}

template <class T>
void for_every_case(const std::string& collisions, const std::vector<const char*>& dts, long long min_impacts,
                    const std::string& scalar) {
    for (const char* dt : dts)
        for (const char* preset : {"book-code.toml", "book-text.toml"})
            for (const char* integrator : {"symplectic", "heun", "rk4"})
                expect_grid_changes_nothing<T>(collisions, preset, integrator, scalar, dt, min_impacts);
}

TEST(SplitBroadphase, GridGivesTheSameBitsAsEveryObstacleInDouble) {
    for_every_case<double>("split", {"0.02"}, 90, "double");
}

TEST(SplitBroadphase, GridGivesTheSameBitsAsEveryObstacleInFloat) {
    for_every_case<float>("split", {"0.02"}, 90, "float");
}

TEST(SweptBroadphase, GridGivesTheSameBitsAsEveryObstacleInDouble) {
    for_every_case<double>("swept", {"0.02", "0.1"}, 85, "double");
}

TEST(SweptBroadphase, GridGivesTheSameBitsAsEveryObstacleInFloat) {
    for_every_case<float>("swept", {"0.02", "0.1"}, 85, "float");
}

}  // namespace
}  // namespace eulerlab
