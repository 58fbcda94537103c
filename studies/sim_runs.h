// Two ways the stability and cost studies drive the simulator, both by stepping a world
// by hand: run_simulation times every step with two clock_gettime calls (about 1.5 us
// each on the CI machine), which would swamp the cost of a small scene's step.
#pragma once

#include <ctime>
#include <optional>

#include "sim/run.h"
#include "sim/stability.h"
#include "sim/step.h"
#include "sim/trajectory.h"
#include "sim/world.h"

namespace eulerlab::sim_runs {

struct Sampled {
    Trajectory traj;
    long long steps = 0, substeps = 0;
    std::optional<Instability> bad;   // the first unstable sample, if any
};

// Runs the plan to t_end and keeps every `every`-th state (and the last); stops at the
// first sample that is unstable.
template <class T>
Sampled sampled_run(const Plan<T>& plan, long long every) {
    Sampled out;
    World<T> w = make_world(plan, false);
    const long long n = step_count(plan.run.t_end, plan.run.dt).value();
    const SampleSink<T> sink = collect_into<T>(out.traj);
    sink(0.0, w.state);
    for (long long k = 1; k <= n; ++k) {
        step(w);
        if (k % every != 0 && k != n) continue;
        out.bad = find_instability(w);
        if (out.bad) break;
        sink(w.t, w.state);
    }
    out.steps = w.steps;
    out.substeps = w.substeps;
    return out;
}

// The calling thread's CPU time: a parallel sweep (studies/sweep.h) runs other
// configurations in other threads at the same time, which the process clock would count.
inline double thread_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct Timed {
    double seconds = 0.0;   // CPU seconds of one run, stepping only
    long long substeps = 0;
    bool stable = true;
};

// CPU time of stepping the plan to t_end once (world built outside the clock), the mean
// over as many runs as fill min_seconds.
template <class T>
Timed timed_run(const Plan<T>& plan, double min_seconds) {
    const long long n = step_count(plan.run.t_end, plan.run.dt).value();
    Timed out;
    double total = 0.0;
    int runs = 0;
    do {
        World<T> w = make_world(plan, false);
        const double c0 = thread_cpu_seconds();
        for (long long k = 0; k < n; ++k) step(w);
        total += thread_cpu_seconds() - c0;
        ++runs;
        out.substeps = w.substeps;
        out.stable = out.stable && !find_instability(w);
    } while (total < min_seconds);
    out.seconds = total / double(runs);
    return out;
}

}  // namespace eulerlab::sim_runs
