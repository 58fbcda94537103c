// The run loop: step a world from t = 0 to t_end, hand each sample to a sink, stop at
// the first numerically unstable state. The particles are stepped in plan.run.threads
// blocks (sim/blocked_world.h); samples, events and the instability found do not depend
// on the number.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "sim/events.h"
#include "sim/plan.h"
#include "sim/stability.h"
#include "sim/trajectory.h"

namespace eulerlab {

struct RunOptions {
    long long steps_per_sample = 1;   // >= 1; the last sample is at t_end whatever this is
    bool record_events = false;
    bool keep_events = true;          // false: events are counted, not kept (bounded memory)
    // When set, asked after every outer step with the steps and inner steps so far; false
    // stops the run there (RunOutcome::stopped). A bound on counted work (studies/tune.h)
    // that holds inside a sample block, where one outer step of the adaptive integrator
    // can take up to 3e5 inner steps per particle.
    std::function<bool(long long steps, long long substeps)> keep_going = nullptr;
};

struct RunOutcome {
    long long steps = 0;              // outer steps of dt
    long long substeps = 0;           // inner steps (substep, adaptive)
    double cpu_seconds = 0.0;         // stepping and the stability check, without the sinks (all threads)
    std::size_t threads = 1;          // threads the particles were stepped on
    std::size_t blocks = 1;           // blocks they were stepped in (sim/blocked_world.h)
    std::optional<Instability> instability;
    bool stopped = false;             // RunOptions::keep_going said stop (no sample after it)
    EventLog events;                  // when recorded and kept
    long long event_count = 0;        // events recorded, kept or not
};

template <class T>
using SampleSink = std::function<void(double t, const State<T>& state)>;

// Steps the plan for round(t_end/dt) steps; std::invalid_argument when t_end is not a
// whole number of steps (see step_count; the scene loader refuses such scenes).
template <class T>
RunOutcome run_simulation(const Plan<T>& plan, const RunOptions& opt, const SampleSink<T>& sink);

// round(t_end/dt) when t_end is within 1e-9 relative of a whole number of steps, at
// least 1 and at most max_steps (scene_limits.h).
std::optional<long long> step_count(double t_end, double dt);

// Time of step k: the double nearest to k·dt for the decimal dt of the scene. When 1/dt
// is a whole number N (dt = 0.1, 0.01, 0.05, ...), k/N is that double (0.3 prints as
// 0.3, where 3·0.1 would print as 0.30000000000000004); otherwise k·dt.
double step_time(long long k, double dt);

// A sink that keeps every sample in a trajectory (in double).
template <class T>
SampleSink<T> collect_into(Trajectory& out);

extern template RunOutcome run_simulation(const Plan<float>&, const RunOptions&, const SampleSink<float>&);
extern template RunOutcome run_simulation(const Plan<double>&, const RunOptions&, const SampleSink<double>&);
extern template SampleSink<float> collect_into<float>(Trajectory&);
extern template SampleSink<double> collect_into<double>(Trajectory&);

}  // namespace eulerlab
