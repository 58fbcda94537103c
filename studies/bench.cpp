#include "studies/bench.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "sim/blocked_world.h"
#include "sim/book_port.h"
#include "sim/isa.h"
#include "sim/plan.h"

namespace eulerlab {

namespace {

double wall_now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

template <class T>
bool same_bits(const State<T>& a, const State<T>& b) {
    return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.vx, b.vx) && same_bits(a.vy, b.vy);
}

template <class T>
BenchResult bench_plan(const Plan<T>& plan, const BenchOptions& opt) {
    BenchResult r;
    r.threads = resolve_threads(plan.run.threads, plan.particle_count(), plan.run.integrator);
    r.particles = plan.particle_count();
    r.obstacles = plan.obstacles.size();
    r.steps = opt.steps;
    r.scalar = to_string(plan.run.scalar);
    r.repetitions = opt.repetitions;
    r.isa = to_string(active_isa());
    r.identical = true;
    EventLog no_events;
    State<T> fast_final;
    for (int rep = 0; rep < opt.repetitions; ++rep) {
        // Set-up (copying the plan into objects or blocks, starting threads) is not timed.
        book::Simulation<T> port = book::make_simulation(plan);
        double t0 = wall_now();
        for (long long k = 0; k < opt.steps; ++k) port.UpdateSimulation();
        r.port_seconds.push_back(wall_now() - t0);

        BlockedWorld<T> fast = make_blocked_world(plan, false, r.threads);
        t0 = wall_now();
        advance(fast, opt.steps, false, no_events);
        r.fast_seconds.push_back(wall_now() - t0);

        gather_state(fast, fast_final);
        r.identical = r.identical && same_bits(book::units_state(port), fast_final);
    }
    const double work = double(r.particles) * double(r.steps) / 1e6;
    r.port_mps = work / median(r.port_seconds);
    r.fast_mps = work / median(r.fast_seconds);
    r.ratio = r.fast_mps / r.port_mps;
    return r;
}

}  // namespace

BenchResult run_bench(const Scene& scene, const BenchOptions& opt) {
    if (scene.run.integrator != IntegratorKind::book || scene.run.collisions != CollisionMode::discrete ||
        effective_response(scene.run) != ResponseMode::force)
        throw std::invalid_argument("bench compares the literal port of the book's loop, which is the book "
                                    "integrator with discrete collisions and the force response; the scene asks for " +
                                    std::string(to_string(scene.run.integrator)) + ", " +
                                    to_string(scene.run.collisions) + ", " + to_string(effective_response(scene.run)));
    if (opt.steps < 1 || opt.repetitions < 1) throw std::invalid_argument("bench: steps and repetitions must be >= 1");
    if (stored_as_float(scene.run.scalar)) return bench_plan(compile_plan<float>(scene), opt);
    return bench_plan(compile_plan<double>(scene), opt);
}

}  // namespace eulerlab
