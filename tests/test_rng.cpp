#include <gtest/gtest.h>

#include "sim/plan.h"
#include "sim/rng.h"

namespace eulerlab {
namespace {

TEST(Rng, SameSeedSameSequence) {
    Rng a(42), b(42), c(43);
    bool differs = false;
    for (int i = 0; i < 100; ++i) {
        const auto va = a.uniform_int(0, 1000);
        EXPECT_EQ(va, b.uniform_int(0, 1000));
        differs |= va != c.uniform_int(0, 1000);
    }
    EXPECT_TRUE(differs);
}

TEST(Rng, IntegerRangeIsInclusive) {
    Rng r(7);
    bool lo = false, hi = false;
    for (int i = 0; i < 2000; ++i) {
        const auto v = r.uniform_int(3, 6);
        ASSERT_GE(v, 3);
        ASSERT_LE(v, 6);
        lo |= v == 3;
        hi |= v == 6;
    }
    EXPECT_TRUE(lo && hi);
}

TEST(Layout, IntegerSpawnInsideRectangleAndObstaclesIndependentOfParticleCount) {
    Scene s;
    s.particles = ParticleGroupDef{};
    s.particles->count = 200;
    s.particles->integer_spawn = true;
    s.obstacles = ObstacleGroupDef{};
    const Layout a = make_layout(s);
    for (const Vec2d& p : a.particle_position) {
        EXPECT_EQ(p.x, static_cast<double>(static_cast<long>(p.x)));
        EXPECT_GE(p.x, 412.0);
        EXPECT_LE(p.x, 612.0);
        EXPECT_GE(p.y, 718.0);
        EXPECT_LE(p.y, 768.0);
    }
    s.particles->count = 10;
    const Layout b = make_layout(s);
    ASSERT_EQ(a.obstacle_center.size(), 15u);
    for (std::size_t k = 0; k < a.obstacle_center.size(); ++k) {
        EXPECT_EQ(a.obstacle_center[k].x, b.obstacle_center[k].x);
        EXPECT_EQ(a.obstacle_center[k].y, b.obstacle_center[k].y);
    }
}

}  // namespace
}  // namespace eulerlab
