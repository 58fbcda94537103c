// The broadphase of the discrete obstacle test (sim/obstacle_grid.h): a cell lists every
// obstacle the exact test can meet from inside it, and the fast path with the grid gives
// the literal port's all-pairs bits with a thousand small, overlapping obstacles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "sim/book_port.h"
#include "sim/obstacle_grid.h"
#include "sim/scene_toml.h"
#include "tests/sim_fixtures.h"

namespace eulerlab {
namespace {

// The code preset with a thousand obstacles of radius 2 (41% of their region within a
// shell), particles spawned just above it so that 150 steps cross it and land.
Scene crowded_scene(const std::string& scalar, int particles) {
    return load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/book-code.toml",
                           {"run.scalar=\"" + scalar + "\"", "obstacles.count=1000", "obstacles.radius=2",
                            "particles.count=" + std::to_string(particles), "particles.spawn_min=[412.0, 330.0]",
                            "particles.spawn_max=[612.0, 360.0]"});
}

// Every obstacle the all-pairs test meets from a point is in the point's cell list.
template <class T>
void expect_cells_cover_contacts(const std::string& scalar) {
    const Plan<T> plan = compile_plan<T>(crowded_scene(scalar, 10));
    const ObstacleGrid<T> g = build_obstacle_grid(plan);
    const Obstacles<T>& ob = plan.obstacles;
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> ux(300.0, 724.0), uy(90.0, 320.0);
    const T r = plan.props.radius[0];
    long long met = 0;
    for (int q = 0; q < 200000; ++q) {
        const T x = static_cast<T>(ux(gen)), y = static_cast<T>(uy(gen));
        const std::int64_t c = grid_cell(g, x, y);
        for (std::size_t k = 0; k < ob.size(); ++k) {
            const T dx = x - ob.cx[k], dy = y - ob.cy[k];
            if (!(std::sqrt(dx * dx + dy * dy) - (r + ob.radius[k]) <= ob.tolerance[k])) continue;
            ++met;
            ASSERT_GE(c, 0) << "point (" << x << ", " << y << ") meets obstacle " << k << " outside the grid";
            const auto* b = g.id.data() + g.start[std::size_t(c)];
            const auto* e = g.id.data() + g.start[std::size_t(c) + 1];
            ASSERT_TRUE(std::binary_search(b, e, std::uint32_t(k)))
                << "point (" << x << ", " << y << ") meets obstacle " << k << ", not listed in cell " << c;
        }
    }
    EXPECT_GT(met, 50000);  // the points do meet obstacles (about 41% of the region)
    // And the lists are short: the grid prunes (mean entries per cell, measured 1.0).

    EXPECT_LT(double(g.id.size()) / double(g.start.size() - 1), 3.0);
}

TEST(ObstacleGrid, CellsCoverEveryContactListing) { expect_cells_cover_contacts<float>("listing"); }
TEST(ObstacleGrid, CellsCoverEveryContactDouble) { expect_cells_cover_contacts<double>("double"); }

template <class T>
bool same_state(const State<T>& a, const State<T>& b) {
    const std::size_t bytes = a.size() * sizeof(T);
    return a.size() == b.size() && std::memcmp(a.x.data(), b.x.data(), bytes) == 0 &&
           std::memcmp(a.y.data(), b.y.data(), bytes) == 0 && std::memcmp(a.vx.data(), b.vx.data(), bytes) == 0 &&
           std::memcmp(a.vy.data(), b.vy.data(), bytes) == 0;
}

// Step by step against the port; the run must include steps where one particle meets
// several obstacles (their impulses add in obstacle order). With events recorded (the
// walks note each contact) and without (the bench's path).
template <class T>
void expect_port_bits(const std::string& scalar) {
    const Plan<T> plan = compile_plan<T>(crowded_scene(scalar, 500));
    book::Simulation<T> port = book::make_simulation(plan);
    World<T> fast = make_world(plan, true);
    World<T> quiet = make_world(plan, false);
    long long multiple = 0, obstacle_events = 0;
    for (int k = 1; k <= 150; ++k) {
        port.UpdateSimulation();
        step(fast);
        step(quiet);
        ASSERT_TRUE(same_state(book::units_state(port), fast.state)) << scalar << " step " << k;
        ASSERT_TRUE(same_state(book::units_state(port), quiet.state)) << scalar << " step " << k << ", no events";
        std::vector<int> per_particle(plan.particle_count(), 0);
        for (const ImpactEvent& e : fast.events) {
            if (e.kind != EventKind::obstacle) continue;
            ++obstacle_events;
            if (++per_particle[e.id] == 2) ++multiple;
        }
        fast.events.clear();
    }
    EXPECT_GT(obstacle_events, 1000) << scalar;
    EXPECT_GT(multiple, 10) << scalar;
}

// The lane pass reads one cache line per block (float; two in double) only if every block
// starts a line, whatever the alignment the allocator gave the vector.
template <class T>
void expect_blocks_start_cache_lines(const std::string& scalar) {
    const ObstacleGrid<T> g = build_obstacle_grid(compile_plan<T>(crowded_scene(scalar, 10)));
    ASSERT_GT(g.blocks.size(), 1000u);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(g.block(0)) % 64, 0u) << scalar;
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(g.block(1)) % 64, 0u) << scalar;
}

TEST(ObstacleGrid, BlocksStartCacheLinesFloat) { expect_blocks_start_cache_lines<float>("float"); }
TEST(ObstacleGrid, BlocksStartCacheLinesDouble) { expect_blocks_start_cache_lines<double>("double"); }

TEST(ObstacleGrid, FastPathMatchesAllPairsPortListing) { expect_port_bits<float>("listing"); }
TEST(ObstacleGrid, FastPathMatchesAllPairsPortFloat) { expect_port_bits<float>("float"); }
TEST(ObstacleGrid, FastPathMatchesAllPairsPortDouble) { expect_port_bits<double>("double"); }

}  // namespace
}  // namespace eulerlab
