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

// The calling thread's CPU time: a parallel sweep (studies/sweep.h) runs other
// configurations in other threads at the same time, which the process clock would count.
inline double thread_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Runs the plan to t_end and keeps every `every`-th state (and the last); stops at the
// first sample that is unstable. With `stepping_seconds`, the thread's CPU time of the
// steps alone is added up there (the clock read around each block of steps between two
// samples, not around the samples and stability checks): a timing of the whole run, as
// timed_run takes one, that a study can use as its first repetition instead of running
// the plan once more.
template <class T>
Sampled sampled_run(const Plan<T>& plan, long long every, double* stepping_seconds = nullptr) {
    Sampled out;
    World<T> w = make_world(plan, false);
    const long long n = step_count(plan.run.t_end, plan.run.dt).value();
    const SampleSink<T> sink = collect_into<T>(out.traj);
    sink(0.0, w.state);
    double cpu = 0.0, c0 = stepping_seconds ? thread_cpu_seconds() : 0.0;
    for (long long k = 1; k <= n; ++k) {
        step(w);
        if (k % every != 0 && k != n) continue;
        if (stepping_seconds) cpu += thread_cpu_seconds() - c0;
        out.bad = find_instability(w);
        if (out.bad) break;
        sink(w.t, w.state);
        if (stepping_seconds) c0 = thread_cpu_seconds();
    }
    out.steps = w.steps;
    out.substeps = w.substeps;
    if (stepping_seconds) *stepping_seconds = cpu;
    return out;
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
