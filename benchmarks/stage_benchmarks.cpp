// Google Benchmark micro-benchmarks of the stages of one step (sim/step.h) on the code
// preset in its own arithmetic, mid-fall (200 steps in, when the units are among the
// obstacles and on the ground). Not a test: run by hand, e.g.
//   build/benchmarks/eulerlab_stage_benchmarks --benchmark_format=json > stages.json
// Each stage runs over N particles per iteration; items_per_second is particles/s.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sim/contacts.h"
#include "sim/integrators.h"
#include "sim/plan.h"
#include "sim/scene_toml.h"
#include "sim/step.h"
#include "sim/world.h"

namespace {

using namespace eulerlab;

constexpr long long kWarmSteps = 200;

// The plan outlives the world that points to it: one per particle count and layout, kept.
// crowded: the thousand small obstacles of issue 11 (count 1000, radius 2) instead of 15.
const Plan<float>& code_preset(long long particles, bool crowded = false) {
    static std::map<std::pair<long long, bool>, Plan<float>> plans;
    auto it = plans.find({particles, crowded});
    if (it == plans.end()) {
        std::vector<std::string> set = {"particles.count=" + std::to_string(particles)};
        if (crowded) set.insert(set.end(), {"obstacles.count=1000", "obstacles.radius=2"});
        const Scene s = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/book-code.toml", set);
        it = plans.emplace(std::make_pair(particles, crowded), compile_plan<float>(s)).first;
    }
    return it->second;
}

World<float> mid_fall(long long particles, bool crowded = false) {
    World<float> w = make_world(code_preset(particles, crowded), false);
    for (long long k = 0; k < kWarmSteps; ++k) step(w);
    return w;
}

void finish(benchmark::State& st, long long particles) {
    st.SetItemsProcessed(st.iterations() * particles);
}

void BM_Forces(benchmark::State& st) {
    World<float> w = mid_fall(st.range(0));
    const std::size_t n = w.state.size();
    for (auto _ : st) {
        w.forces.run({w.plan, w.state.vx.data(), w.state.vy.data(), w.scratch.fx.data(), w.scratch.fy.data(), n});
        benchmark::DoNotOptimize(w.scratch.fx.data());
        benchmark::ClobberMemory();
    }
    finish(st, st.range(0));
}

// The state is put back (untimed) before each pass: a second pass over the state the
// first one left would meet the same particles again, now pushed onto the surfaces.
void BM_DiscreteContacts(benchmark::State& st) {
    World<float> w = mid_fall(st.range(0));
    const State<float> start = w.state;
    const float h = static_cast<float>(w.plan->run.dt);
    for (auto _ : st) {
        st.PauseTiming();
        w.state = start;
        st.ResumeTiming();
        discrete_contacts(w, w.t, h, w.plan->run.dt, true);
        benchmark::ClobberMemory();
    }
    finish(st, st.range(0));
}

void BM_Integrate(benchmark::State& st) {
    World<float> w = mid_fall(st.range(0));
    const float h = static_cast<float>(w.plan->run.dt);
    for (auto _ : st) {
        update_free_flight(w, IntegratorKind::book, h, true);
        benchmark::ClobberMemory();
    }
    finish(st, st.range(0));
}

void BM_Wrap(benchmark::State& st) {
    World<float> w = mid_fall(st.range(0));
    for (auto _ : st) {
        wrap_positions(w, w.t);
        benchmark::ClobberMemory();
    }
    finish(st, st.range(0));
}

void BM_WholeStep(benchmark::State& st) {
    World<float> w = mid_fall(st.range(0));
    for (auto _ : st) {
        step(w);
        benchmark::ClobberMemory();
    }
    finish(st, st.range(0));
}

// The whole step among 1000 obstacles of radius 2: its time over BM_WholeStep's is what a
// particle-step costs with the crowded layout against the preset's 15 obstacles.
void BM_WholeStepCrowded(benchmark::State& st) {
    World<float> w = mid_fall(st.range(0), true);
    for (auto _ : st) {
        step(w);
        benchmark::ClobberMemory();
    }
    finish(st, st.range(0));
}

BENCHMARK(BM_Forces)->Arg(1000)->Arg(10000);
BENCHMARK(BM_DiscreteContacts)->Arg(1000)->Arg(10000);
BENCHMARK(BM_Integrate)->Arg(1000)->Arg(10000);
BENCHMARK(BM_Wrap)->Arg(1000)->Arg(10000);
BENCHMARK(BM_WholeStep)->Arg(1000)->Arg(10000);
BENCHMARK(BM_WholeStepCrowded)->Arg(1000)->Arg(10000);

}  // namespace

BENCHMARK_MAIN();
