// The fast path against the literal port of the chapter: the same numbers in the same
// arithmetic, step by step, on both presets and in every arithmetic; and both against
// the published program itself (digests of its final state).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "sim/book_port.h"
#include "sim/scene_toml.h"
#include "tests/sim_fixtures.h"

namespace eulerlab {
namespace {

template <class T>
bool same_bits(T a, T b) { return std::memcmp(&a, &b, sizeof(T)) == 0 || (a == b); }

Scene preset_scene(const std::string& preset, std::vector<std::string> overrides = {}) {
    return load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/" + preset, overrides);
}

// Returns the wraps the port made (a jump of more than half the window in x or y).
template <class T>
long long expect_identical_runs(const Scene& scene, int steps, const std::string& preset) {
    const Plan<T> plan = compile_plan<T>(scene);
    EXPECT_EQ(plan.run.integrator, IntegratorKind::book);
    EXPECT_EQ(plan.response, ResponseMode::force);
    book::Simulation<T> port = book::make_simulation(plan);
    World<T> fast = make_world(plan, false);
    long long contacts = 0, wraps = 0;
    for (int k = 1; k <= steps; ++k) {
        const State<T> before = book::units_state(port);
        port.UpdateSimulation();
        step(fast);
        for (const auto& u : port.Units) contacts += u.bCollision;
        const State<T> ref = book::units_state(port);
        for (std::size_t i = 0; i < ref.size(); ++i) {
            wraps += std::abs(double(ref.x[i]) - double(before.x[i])) > 0.5 * plan.world.width ||
                     std::abs(double(ref.y[i]) - double(before.y[i])) > 0.5 * plan.world.height;
            const bool same = same_bits(ref.x[i], fast.state.x[i]) && same_bits(ref.y[i], fast.state.y[i]) &&
                              same_bits(ref.vx[i], fast.state.vx[i]) && same_bits(ref.vy[i], fast.state.vy[i]);
            if (!same) ADD_FAILURE() << preset << " step " << k << " particle " << i << ": port (" << ref.x[i] << ", "
                              << ref.y[i] << ", " << ref.vx[i] << ", " << ref.vy[i] << ") fast ("
                              << fast.state.x[i] << ", " << fast.state.y[i] << ", " << fast.state.vx[i] << ", "
                              << fast.state.vy[i] << ")";
            if (!same) return wraps;
        }
    }
    // The comparison covered impacts, not only free fall.
    EXPECT_GT(contacts, 1000) << preset;
    return wraps;
}

template <class T>
long long expect_identical_runs(const std::string& preset, int steps, const std::string& scalar,
                                std::vector<std::string> overrides = {}) {
    overrides.push_back("run.scalar=\"" + scalar + "\"");
    return expect_identical_runs<T>(preset_scene(preset, overrides), steps, preset);
}

// The preset's particles and, beside them, particles of other masses and sizes near the
// ground: Properties::uniform is false, and the folded ground's loop must read each
// particle's own properties (with the preset alone it reads the first particle's).
template <class T>
void expect_mixed_particles_match_port(const std::string& scalar) {
    Scene scene = preset_scene("book-code.toml", {"obstacles.count=0", "particles.count=300",
                                                  "run.scalar=\"" + scalar + "\""});
    EXPECT_TRUE(compile_plan<T>(scene).props.uniform);
    for (int k = 0; k < 60; ++k)
        add_particle(scene, {20.0 + 16.0 * k, 101.0 + 9.0 * (k % 5)}, {2.0 - k % 3, -1.0 * (k % 7)},
                     k % 2 ? 3.0 : 0.5, 0.05 + 0.05 * (k % 4));
    const Plan<T> plan = compile_plan<T>(scene);
    EXPECT_FALSE(plan.props.uniform);
    EXPECT_FALSE(slice_plan(plan, 0, plan.particle_count()).props.uniform);
    EXPECT_TRUE(slice_plan(plan, 60, 360).props.uniform);  // the preset's alone (after the listed ones)
    expect_identical_runs<T>(scene, 300, "book-code.toml with mixed particles, " + scalar);
}

TEST(BookPort, FastPathMatchesPortBookTextListing) { expect_identical_runs<float>("book-text.toml", 300, "listing"); }
TEST(BookPort, FastPathMatchesPortBookCodeListing) { expect_identical_runs<float>("book-code.toml", 300, "listing"); }
TEST(BookPort, FastPathMatchesPortBookTextFloat) { expect_identical_runs<float>("book-text.toml", 300, "float"); }
TEST(BookPort, FastPathMatchesPortBookCodeFloat) { expect_identical_runs<float>("book-code.toml", 300, "float"); }
TEST(BookPort, FastPathMatchesPortBookTextDouble) { expect_identical_runs<double>("book-text.toml", 300, "double"); }
TEST(BookPort, FastPathMatchesPortBookCodeDouble) { expect_identical_runs<double>("book-code.toml", 300, "double"); }

// The presets' units never leave the window in 300 steps: a 50 m/s wind and a launch
// upwards from the top make them wrap in x and in y (the text wraps both; back at y = 0
// they meet the ground from below), and the fast path's
// branch-free wrap must keep the port's bits there too.
void expect_wrapping_runs(const std::string& scalar, std::vector<std::string> wrap = {}) {
    for (const char* o : {"wind.speed=50.0", "particles.velocity=[0.0, 150.0]", "particles.spawn_min=[412.0, 700.0]",
                          "particles.spawn_max=[612.0, 760.0]"})
        wrap.push_back(o);
    const long long wraps = scalar == "double" ? expect_identical_runs<double>("book-text.toml", 300, scalar, wrap)
                                               : expect_identical_runs<float>("book-text.toml", 300, scalar, wrap);
    EXPECT_GT(wraps, 1000) << scalar;
}

// Without obstacles the ground test is folded into the kick (sim/fused_kick.h).
TEST(BookPort, FastPathMatchesPortWithoutObstaclesListing) {
    expect_identical_runs<float>("book-code.toml", 300, "listing", {"obstacles.count=0"});
}
TEST(BookPort, FastPathMatchesPortWithoutObstaclesFloat) {
    expect_identical_runs<float>("book-code.toml", 300, "float", {"obstacles.count=0"});
}
TEST(BookPort, FastPathMatchesPortWithoutObstaclesDouble) {
    expect_identical_runs<double>("book-code.toml", 300, "double", {"obstacles.count=0"});
}

TEST(BookPort, MixedParticlesMatchPortWithoutObstaclesListing) { expect_mixed_particles_match_port<float>("listing"); }
TEST(BookPort, MixedParticlesMatchPortWithoutObstaclesFloat) { expect_mixed_particles_match_port<float>("float"); }
TEST(BookPort, MixedParticlesMatchPortWithoutObstaclesDouble) { expect_mixed_particles_match_port<double>("double"); }

TEST(BookPort, FastPathMatchesPortWhenUnitsWrapListing) { expect_wrapping_runs("listing"); }
TEST(BookPort, FastPathMatchesPortWhenUnitsWrapFloat) { expect_wrapping_runs("float"); }
TEST(BookPort, FastPathMatchesPortWhenUnitsWrapDouble) { expect_wrapping_runs("double"); }
TEST(BookPort, FastPathMatchesPortWhenUnitsWrapWithoutObstaclesListing) {
    expect_wrapping_runs("listing", {"obstacles.count=0"});
}
TEST(BookPort, FastPathMatchesPortWhenUnitsWrapWithoutObstaclesDouble) {
    expect_wrapping_runs("double", {"obstacles.count=0"});
}

// FNV-1a (64 bit) over the little-endian bytes of the float bits of x, y, vx, vy of
// every unit, units in order.
std::uint64_t state_digest(const State<float>& s) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (std::size_t i = 0; i < s.size(); ++i) {
        for (float v : {s.x[i], s.y[i], s.vx[i], s.vy[i]}) {
            std::uint32_t u;
            std::memcpy(&u, &v, sizeof u);
            for (int k = 0; k < 4; ++k) {
                h ^= (u >> (8 * k)) & 0xffu;
                h *= 0x100000001b3ULL;
            }
        }
    }
    return h;
}

// The published program, pinned. How the digests were made (redo it to check):
// the chapter's example code (repository doughodson/physics-game-dev, folder
// ch08-falling-particles at commit 8cdf8b8: Particle.cpp, Particle.h, main.cpp,
// main.h, mymath.h, winmain.h) compiled with g++ 12 -O2 on x86-64 (SSE, no FMA) with
// the drawing calls stubbed out and srand((unsigned)time(NULL)) replaced by srand(S);
// Initialize(), then UpdateSimulation() 300 times; then the digest above of Units[].
// For book-text the same program with the text's constants: _WINDSPEED 10.0f,
// _RESTITUTION 0.6f, _COLLISION_TOL 0, the text's spawn heights
// (_WINHEIGHT - GetRandomNumber(_WINHEIGHT/2 - _SPAWN_AREA_R, _WINHEIGHT/2)) and the
// y wrap-around (y > _WINHEIGHT -> 0, y < 0 -> _WINHEIGHT) switched on.
struct Pinned {
    const char* preset;
    std::uint32_t seed;
    std::uint64_t digest;
};
constexpr Pinned published[] = {
    {"book-code.toml", 1, 0x8b4fde664a0b004bULL},
    {"book-code.toml", 2, 0x2ace910072a15607ULL},
    {"book-text.toml", 1, 0xbb699822ff9844e9ULL},
    {"book-text.toml", 2, 0x67f10c528c73d9deULL},
};

TEST(BookPort, ListingReproducesThePublishedProgram) {
    for (const Pinned& p : published) {
        const Scene scene = preset_scene(p.preset, {"particles.generator=\"libc\"", "obstacles.generator=\"libc\"",
                                                    "run.seed=" + std::to_string(p.seed)});
        ASSERT_EQ(scene.run.scalar, ScalarKind::listing) << p.preset;
        const Plan<float> plan = compile_plan<float>(scene);
        World<float> fast = make_world(plan, false);
        book::Simulation<float> port = book::make_simulation(plan);
        for (int k = 0; k < 300; ++k) {
            step(fast);
            port.UpdateSimulation();
        }
        EXPECT_EQ(state_digest(fast.state), p.digest) << p.preset << " seed " << p.seed << " (fast path)";
        EXPECT_EQ(state_digest(book::units_state(port)), p.digest) << p.preset << " seed " << p.seed << " (port)";
    }
}

// Positive control: the suite's clean float arithmetic is not the program's.
TEST(BookPort, CleanFloatDiffersFromThePublishedProgram) {
    const Scene scene = preset_scene("book-code.toml", {"particles.generator=\"libc\"", "obstacles.generator=\"libc\"",
                                                        "run.seed=1", "run.scalar=\"float\""});
    const Plan<float> plan = compile_plan<float>(scene);
    World<float> fast = make_world(plan, false);
    for (int k = 0; k < 300; ++k) step(fast);
    EXPECT_NE(state_digest(fast.state), published[0].digest);
}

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
