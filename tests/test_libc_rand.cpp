// The reimplemented glibc rand() against outputs of glibc's own rand() after srand(seed),
// recorded once with glibc 2.36 (Debian 12): a C program calling srand(S) and printing
// rand() five times, then the 1000th value. And the listing's draws for the layout.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "sim/libc_rand.h"
#include "sim/plan.h"
#include "sim/scene_toml.h"

namespace eulerlab {
namespace {

struct Known {
    std::uint32_t seed;
    std::array<std::int32_t, 5> first;
    std::int32_t thousandth;
};

constexpr Known known[] = {
    {1, {1804289383, 846930886, 1681692777, 1714636915, 1957747793}, 1143565421},
    {2, {1505335290, 1738766719, 190686788, 260874575, 747983061}, 2057566690},
    {42, {71876166, 708592740, 1483128881, 907283241, 442951012}, 896784309},
    {4294967295u, {254925627, 1205188300, 366127624, 1401405153, 76053476}, 1892540048},
};

TEST(LibcRand, MatchesGlibcOutputs) {
    for (const Known& k : known) {
        LibcRand r(k.seed);
        for (std::int32_t v : k.first) EXPECT_EQ(r.next(), v) << "seed " << k.seed;
        for (int i = 6; i < 1000; ++i) r.next();
        EXPECT_EQ(r.next(), k.thousandth) << "seed " << k.seed;
    }
}

TEST(LibcRand, SeedZeroIsSeedOne) {
    LibcRand a(0), b(1);
    for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next(), b.next());
}

// srand(1), the seeding call's own draw, then unit 0: x = 412 + 846930886 % 201 = 512,
// y = 768 - 1681692777 % 51 = 759 (the published program's first unit for seed 1).
TEST(LibcRand, ListingLayoutOfBookCode) {
    const Scene scene = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/book-code.toml",
                                        {"particles.generator=\"libc\"", "obstacles.generator=\"libc\""});
    const Layout l = make_layout(scene);
    ASSERT_EQ(l.particle_position.size(), 1000u);
    EXPECT_EQ(l.particle_position[0].x, 512.0);
    EXPECT_EQ(l.particle_position[0].y, 759.0);
    // Every unit and obstacle inside its box, on whole numbers.
    for (const Vec2d& p : l.particle_position) {
        EXPECT_TRUE(p.x >= 412 && p.x <= 612 && p.y >= 718 && p.y <= 768 && p.x == double(long(p.x)));
    }
    ASSERT_EQ(l.obstacle_center.size(), 15u);
    // The published program's first obstacle for seed 1 (its Initialize, printed).
    EXPECT_EQ(l.obstacle_center[0].x, 536.0);
    EXPECT_EQ(l.obstacle_center[0].y, 161.0);
}

}  // namespace
}  // namespace eulerlab
