// Threads (sim/blocked_world.h): a run split over 1, 2 or 3 blocks of particles gives the
// same bits in every sample, the same events in the same order and the same unstable
// particle. A hash of everything a run hands out stands for "the same output".
#include <gtest/gtest.h>

#include "tests/run_digest.h"
#include "tests/sim_fixtures.h"

namespace eulerlab {
namespace {

using test::digest_run;
using test::preset;
using test::RunDigest;

template <class T>
void expect_same_for_1_2_3_threads(const Scene& s, bool expect_events) {
    const RunDigest one = digest_run<T>(s, 1);
    EXPECT_EQ(one.threads, 1u);
    EXPECT_EQ(one.steps, 100);
    EXPECT_EQ(one.sample_count, 101u);
    if (expect_events) {
        EXPECT_GT(one.event_count, 0u);
    }
    for (int threads : {2, 3}) {
        const RunDigest d = digest_run<T>(s, threads);
        EXPECT_EQ(d.threads, std::size_t(threads));
        EXPECT_EQ(d.blocks, std::size_t(threads));  // the split did happen (one block per thread at 200 particles)
        EXPECT_EQ(d.samples, one.samples) << threads << " threads";
        EXPECT_EQ(d.event_count, one.event_count) << threads << " threads";
        EXPECT_EQ(d.events, one.events) << threads << " threads";
    }
}

TEST(Threads, BookCodeIsBitIdenticalFor1_2_3Threads) {
    // 100 steps of the code preset: the units fall without reaching an obstacle yet.
    expect_same_for_1_2_3_threads<float>(preset("book-code.toml", 200, 10.0), false);
}

TEST(Threads, BookCodeWithContactsIsBitIdenticalFor1_2_3Threads) {
    // Spawned across the window among the obstacles, moving left and down: ground,
    // obstacle and wrap events of particles in different blocks fall in the same steps
    // (the order of a single block's stages, ground then obstacles, is not id order).
    Scene s = preset("book-code.toml", 200, 10.0);
    s.particles->spawn_min = {0.0, 105.0};
    s.particles->spawn_max = {1024.0, 300.0};
    s.particles->velocity = {-40.0, -5.0};
    expect_same_for_1_2_3_threads<float>(s, true);
}

TEST(Threads, ListingWithMixedRadiiIsBitIdenticalFor1_2_3Threads) {
    // Explicit particles of other radii first: every block must carry its own particles'
    // per-particle constants (the listing's double areas, the wind forces), not the first
    // block's.
    Scene s = preset("book-code.toml", 100, 10.0);
    ASSERT_EQ(s.run.scalar, ScalarKind::listing);
    for (int i = 0; i < 60; ++i) add_particle(s, {300.0 + 5.0 * i, 700.0}, {0.0, 0.0}, 1.0, 0.05 + 0.01 * i);
    expect_same_for_1_2_3_threads<float>(s, false);
}

TEST(Threads, Rk4SweptIsBitIdenticalFor1_2_3Threads) {
    Scene s = preset("book-text.toml", 200, 10.0);
    s.run.integrator = IntegratorKind::rk4;
    s.run.collisions = CollisionMode::swept;
    s.run.response = ResponseMode::impulse;
    s.run.scalar = ScalarKind::f64;
    expect_same_for_1_2_3_threads<double>(s, true);
}

// The adaptive integrator steps each particle with its own step size, so it splits like
// the fixed-step ones (substep, whose one step size the worst particle sets, does not).
// Spawned among book-text's obstacles so that the 10 s see contacts of particles in
// different blocks within the same steps; split contacts keep the error control on.
Scene adaptive_among_obstacles(CollisionMode collisions) {
    Scene s = preset("book-text.toml", 200, 10.0);
    s.particles->spawn_min = {312.0, 130.0};
    s.particles->spawn_max = {712.0, 330.0};
    s.run.integrator = IntegratorKind::adaptive;
    s.run.collisions = collisions;
    s.run.response = ResponseMode::impulse;
    s.run.scalar = ScalarKind::f64;
    return s;
}

TEST(Threads, AdaptiveSweptIsBitIdenticalFor1_2_3Threads) {
    expect_same_for_1_2_3_threads<double>(adaptive_among_obstacles(CollisionMode::swept), true);
}

TEST(Threads, AdaptiveSplitIsBitIdenticalFor1_2_3Threads) {
    expect_same_for_1_2_3_threads<double>(adaptive_among_obstacles(CollisionMode::split), true);
}

TEST(Threads, SubstepStaysOneBlock) {
    Scene s = preset("book-text.toml", 200, 10.0);
    s.run.integrator = IntegratorKind::substep;
    s.run.threads = 3;
    const RunDigest d = digest_run<float>(s, 3);
    EXPECT_EQ(d.threads, 1u);
    EXPECT_EQ(d.blocks, 1u);
}

// A run reports the threads it ran on and, apart, the cache blocks: 5000 particles on two
// threads are 3 blocks of at most 2048 rounded up to 2 per thread (sim/blocked_world.h).
TEST(Threads, RunCountsThreadsAndBlocksApart) {
    Scene s = preset("book-code.toml", 5000, 0.2);
    s.run.threads = 2;
    const RunOutcome r = run_simulation<float>(compile_plan<float>(s), RunOptions{}, [](double, const State<float>&) {});
    EXPECT_EQ(r.threads, 2u);
    EXPECT_EQ(r.blocks, 4u);
}

TEST(Threads, TheSameUnstableParticleIsReportedForAnySplit) {
    // 30 particles in the book's wind; particles 17 and 25 are smoke (1 g, r = 5 cm),
    // which blows up with explicit drag at dt = 0.1 s. The lowest id must be reported,
    // at the same step, wherever the split falls.
    Scene s = test::one_particle({100, 500}, {0, 0}, 0.1, 20.0);
    for (int i = 1; i < 30; ++i) add_particle(s, {100.0 + i, 500.0}, {0.0, 0.0});
    for (std::size_t i : {17u, 25u}) {
        s.particle[i].mass = 0.001;
        s.particle[i].radius = 0.05;
    }
    s.gravity = GravityDef{};
    s.drag = DragDef{};
    s.wind = WindDef{};
    std::optional<Instability> first;
    for (int threads : {1, 2, 3, 7}) {
        s.run.threads = threads;
        const Plan<float> plan = compile_plan<float>(s);
        const RunOutcome r = run_simulation<float>(plan, RunOptions{}, [](double, const State<float>&) {});
        ASSERT_TRUE(r.instability.has_value()) << threads;
        if (!first) first = r.instability;
        EXPECT_EQ(r.instability->id, 17u) << threads;
        EXPECT_EQ(r.instability->t, first->t) << threads;
        EXPECT_EQ(r.instability->vx, first->vx) << threads;
    }
}

}  // namespace
}  // namespace eulerlab
