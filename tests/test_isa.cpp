// The instruction set paths (sim/isa.h): the hot loops compiled for AVX2 and for the
// build's baseline give the same bits in every sample and every event, in each arithmetic,
// with and without obstacles and contacts, with events recorded (the ordered stages) and
// without (the branch-free kernels, and without obstacles the ground folded into the
// kick), with the force and the impulse response. On each path the event-free kernels
// must give the samples of the ordered stages.
#include <gtest/gtest.h>

#include "sim/isa.h"
#include "tests/run_digest.h"

namespace eulerlab {
namespace {

using test::digest_run;
using test::RunDigest;

// Restores the path the process had, whatever a test set.
struct IsaGuard {
    Isa saved = active_isa();
    ~IsaGuard() { set_isa(saved); }
};

// 333 particles: not a multiple of any vector width, so every loop runs its tail too.
Scene code_preset(ScalarKind scalar) {
    Scene s = test::preset("book-code.toml", 333, 10.0);
    s.run.scalar = scalar;
    return s;
}

// Spawned across the window among the obstacles, moving left and down: ground, obstacle
// and wrap contacts in the first steps.
Scene among_obstacles(ScalarKind scalar) {
    Scene s = code_preset(scalar);
    s.particles->spawn_min = {0.0, 105.0};
    s.particles->spawn_max = {1024.0, 300.0};
    s.particles->velocity = {-40.0, -5.0};
    return s;
}

template <class T>
void expect_same_on_both_paths(const Scene& s, bool expect_events) {
    if (!isa_supported(Isa::avx2)) GTEST_SKIP() << "no AVX2 path in this build or on this CPU";
    IsaGuard guard;
    std::uint64_t samples[2] = {};
    for (bool events : {false, true}) {
        ASSERT_TRUE(set_isa(Isa::baseline));
        const RunDigest base = digest_run<T>(s, 1, events);
        ASSERT_TRUE(set_isa(Isa::avx2));
        const RunDigest avx2 = digest_run<T>(s, 1, events);
        EXPECT_EQ(base.sample_count, 101u);
        EXPECT_EQ(avx2.samples, base.samples) << "events recorded: " << events;
        EXPECT_EQ(avx2.event_count, base.event_count) << "events recorded: " << events;
        EXPECT_EQ(avx2.events, base.events) << "events recorded: " << events;
        if (events && expect_events) {
            EXPECT_GT(base.event_count, 0u);
        }
        samples[events] = base.samples;
    }
    EXPECT_EQ(samples[false], samples[true]) << "the kernels without events against the ordered stages";
}

class IsaPaths : public ::testing::TestWithParam<ScalarKind> {
protected:
    void both(const Scene& s, bool expect_events) {
        if (stored_as_float(GetParam())) expect_same_on_both_paths<float>(s, expect_events);
        else expect_same_on_both_paths<double>(s, expect_events);
    }
};

TEST_P(IsaPaths, FallingFromTheSpawnIsBitIdentical) { both(code_preset(GetParam()), false); }

TEST_P(IsaPaths, ContactsAmongObstaclesAreBitIdentical) { both(among_obstacles(GetParam()), true); }

TEST_P(IsaPaths, GroundAndWrapWithoutObstaclesAreBitIdentical) {
    Scene s = among_obstacles(GetParam());
    s.obstacles.reset();
    both(s, true);
}

TEST_P(IsaPaths, KeptLoadsWithoutObstaclesAreBitIdentical) {
    Scene s = among_obstacles(GetParam());
    s.obstacles.reset();
    s.run.contact_loads = ContactLoads::keep;
    both(s, true);
}

TEST_P(IsaPaths, SymplecticEulerWithoutObstaclesIsBitIdentical) {
    Scene s = among_obstacles(GetParam());
    s.obstacles.reset();
    s.run.integrator = IntegratorKind::symplectic;
    s.run.response = ResponseMode::force;
    both(s, true);
}

TEST_P(IsaPaths, ImpulseResponseIsBitIdentical) {
    Scene s = among_obstacles(GetParam());
    s.run.response = ResponseMode::impulse;
    both(s, true);
}

INSTANTIATE_TEST_SUITE_P(Scalars, IsaPaths,
                         ::testing::Values(ScalarKind::listing, ScalarKind::f32, ScalarKind::f64),
                         [](const ::testing::TestParamInfo<ScalarKind>& param) {
                             return std::string(param.param == ScalarKind::listing ? "listing"
                                                : param.param == ScalarKind::f32   ? "float"
                                                                                  : "double");
                         });

TEST(Isa, UnsupportedPathIsRefusedAndBaselineAlwaysRuns) {
    IsaGuard guard;
    EXPECT_TRUE(isa_supported(Isa::baseline));
    EXPECT_TRUE(set_isa(Isa::baseline));
    EXPECT_EQ(active_isa(), Isa::baseline);
    EXPECT_EQ(set_isa(Isa::avx2), isa_supported(Isa::avx2));
    EXPECT_STREQ(to_string(Isa::baseline), "baseline");
    EXPECT_STREQ(to_string(Isa::avx2), "avx2");
}

}  // namespace
}  // namespace eulerlab
