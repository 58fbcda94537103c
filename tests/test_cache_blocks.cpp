// Cache blocks (sim/blocked_world.h): a run of more particles than one block holds is cut
// into several blocks per thread, each stepped through a whole chunk of steps before the
// next; the state and the events must be those of one world stepping every particle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "sim/blocked_world.h"
#include "sim/scene_toml.h"
#include "sim/step.h"

namespace eulerlab {
namespace {

bool same_event(const ImpactEvent& a, const ImpactEvent& b) {
    return std::memcmp(&a.t, &b.t, sizeof a.t) == 0 && a.id == b.id && a.kind == b.kind && a.target == b.target &&
           std::memcmp(&a.vn_in, &b.vn_in, sizeof a.vn_in) == 0 && std::memcmp(&a.vn_out, &b.vn_out, sizeof a.vn_out) == 0;
}

template <class T>
void expect_blocks_match_one_world(const std::string& scalar, int threads) {
    const long long steps = 160, chunk = 7;
    const Scene scene = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/book-code.toml",
                                        {"run.scalar=\"" + scalar + "\"", "particles.count=5000",
                                         "particles.spawn_min=[412.0, 330.0]", "particles.spawn_max=[612.0, 360.0]"});
    const Plan<T> plan = compile_plan<T>(scene);
    // One world; each step's events put in the order the blocks' merge promises.
    World<T> one = make_world(plan, true);
    EventLog expected;
    for (long long k = 0; k < steps; ++k) {
        step(one);
        std::stable_sort(one.events.begin(), one.events.end(), [](const ImpactEvent& a, const ImpactEvent& b) {
            return a.t != b.t ? a.t < b.t : a.id < b.id;
        });
        expected.insert(expected.end(), one.events.begin(), one.events.end());
        one.events.clear();
    }
    BlockedWorld<T> bw = make_blocked_world(plan, true, threads);
    ASSERT_GE(bw.size(), std::size_t(3)) << "5000 particles make several blocks";
    EventLog got;
    while (bw.steps < steps) ASSERT_FALSE(advance(bw, std::min(chunk, steps - bw.steps), true, got).has_value());
    State<T> state;
    gather_state(bw, state);
    const std::size_t bytes = state.size() * sizeof(T);
    EXPECT_EQ(std::memcmp(state.x.data(), one.state.x.data(), bytes), 0) << scalar << " x";
    EXPECT_EQ(std::memcmp(state.y.data(), one.state.y.data(), bytes), 0) << scalar << " y";
    EXPECT_EQ(std::memcmp(state.vx.data(), one.state.vx.data(), bytes), 0) << scalar << " vx";
    EXPECT_EQ(std::memcmp(state.vy.data(), one.state.vy.data(), bytes), 0) << scalar << " vy";
    ASSERT_EQ(got.size(), expected.size()) << scalar;
    EXPECT_GT(got.size(), std::size_t(1000)) << "the run has impacts";
    for (std::size_t e = 0; e < got.size(); ++e) ASSERT_TRUE(same_event(got[e], expected[e])) << scalar << " event " << e;
}

TEST(CacheBlocks, OneThreadListing) { expect_blocks_match_one_world<float>("listing", 1); }
TEST(CacheBlocks, TwoThreadsListing) { expect_blocks_match_one_world<float>("listing", 2); }
TEST(CacheBlocks, TwoThreadsDouble) { expect_blocks_match_one_world<double>("double", 2); }

}  // namespace
}  // namespace eulerlab
