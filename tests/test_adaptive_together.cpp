// The adaptive integrator takes the first trial of a step for all particles in one world
// where enough of them start it with the whole step (sim/adaptive_step.cpp). That must be
// invisible: every particle's states and events are the bits it gets stepped alone, in a
// world of its own (one particle never shares its trial), through discrete, swept and
// split contacts, obstacles with and without an overlap shell, float and double.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "sim/adaptive_step.h"
#include "sim/scene_toml.h"
#include "tests/sim_fixtures.h"

namespace eulerlab {
namespace {

template <class T>
bool same_bits(T a, T b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }

bool same_event(const ImpactEvent& a, const ImpactEvent& b) {
    return same_bits(a.t, b.t) && a.kind == b.kind && a.target == b.target && same_bits(a.vn_in, b.vn_in) &&
           same_bits(a.vn_out, b.vn_out);
}

struct Together {
    long long accepted = 0;  // particle trials the whole world finished together
    long long substeps = 0;
};

// Steps the whole plan and each particle alone for `steps` steps.
template <class T>
Together expect_alone_equals_together(const Scene& scene, long long steps, const std::string& what) {
    const Plan<T> plan = compile_plan<T>(scene);
    World<T> all = make_world(plan, true);
    for (long long k = 0; k < steps; ++k) step(all);
    long long events = 0;
    for (std::size_t i = 0; i < plan.particle_count(); ++i) {
        const Plan<T> one = slice_plan(plan, i, i + 1);
        World<T> alone = make_world(one, true);
        for (long long k = 0; k < steps; ++k) step(alone);
        EXPECT_TRUE(same_bits(alone.state.x[0], all.state.x[i]) && same_bits(alone.state.y[0], all.state.y[i]) &&
                    same_bits(alone.state.vx[0], all.state.vx[i]) && same_bits(alone.state.vy[0], all.state.vy[i]))
            << what << ": particle " << i;
        std::vector<ImpactEvent> mine;
        for (const ImpactEvent& e : all.events)
            if (e.id == i) mine.push_back(e);
        EXPECT_EQ(mine.size(), alone.events.size()) << what << ": particle " << i;
        for (std::size_t k = 0; k < std::min(mine.size(), alone.events.size()); ++k)
            EXPECT_TRUE(same_event(mine[k], alone.events[k])) << what << ": particle " << i << ", event " << k;
        events += static_cast<long long>(alone.events.size());
    }
    EXPECT_GT(events, 0) << what << ": no contact tested";
    return {all.adaptive_particles->accepted_together, all.substeps};
}

struct Case {
    const char* preset;
    std::vector<std::string> overrides;
};

// book-text (obstacles without a shell) and book-code (the 1 m overlap shell), started just
// above the obstacles (whose tops are below 324 m) so that 5 s see contacts.
const Case kCases[] = {
    {"book-text.toml", {"particles.spawn_min=[412.0, 330.0]", "particles.spawn_max=[612.0, 360.0]"}},
    {"book-code.toml", {"particles.spawn_min=[412.0, 330.0]", "particles.spawn_max=[612.0, 360.0]"}},
};

template <class T>
void check_modes(const char* scalar) {
    for (const Case& c : kCases)
        for (const char* collisions : {"discrete", "swept", "split"})
            // dt = 0.002 s: nearly every trial is the whole step and accepted; 0.02 s: some are
            // not whole or are rejected, and those particles are stepped alone.
            for (const double dt : {0.002, 0.02}) {
                std::vector<std::string> o = c.overrides;
                for (const std::string& kv : {std::string("run.integrator=\"adaptive\""),
                                              "run.collisions=\"" + std::string(collisions) + "\"",
                                              std::string("run.response=\"impulse\""),
                                              "run.scalar=\"" + std::string(scalar) + "\"", "run.dt=" + std::to_string(dt),
                                              std::string("particles.count=24")})
                    o.push_back(kv);
                const Scene s = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/" + c.preset, o);
                const std::string what = std::string(c.preset) + " " + collisions + " " + scalar + " dt " +
                                         std::to_string(dt);
                const long long steps = std::llround(5.0 / dt);
                const Together t = expect_alone_equals_together<T>(s, steps, what);
                EXPECT_GT(t.accepted, 0) << what << ": the shared trial was never taken";
                if (dt > 0.01) {
                    EXPECT_GT(t.substeps, 3 * t.accepted) << what << ": no particle was stepped alone";
                }
            }
}

TEST(AdaptiveTogether, EveryParticleGetsItsOwnBitsFloat) { check_modes<float>("float"); }
TEST(AdaptiveTogether, EveryParticleGetsItsOwnBitsDouble) { check_modes<double>("double"); }

}  // namespace
}  // namespace eulerlab
