#include "sim/run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <stdexcept>

#include "sim/scene_limits.h"

#include "sim/blocked_world.h"
#include "sim/step_clock.h"

namespace eulerlab {

namespace {

double cpu_now() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

}  // namespace

std::optional<long long> step_count(double t_end, double dt) {
    if (!(dt > 0.0) || !(t_end > 0.0)) return std::nullopt;
    const double q = t_end / dt;
    const double r = std::round(q);
    // The limit first: it also keeps the cast below in range (q may be inf).
    if (!(r <= max_steps) || r < 1.0 || std::fabs(q - r) > 1e-9 * std::max(1.0, q)) return std::nullopt;
    return static_cast<long long>(r);
}

double step_time(long long k, double dt) { return StepClock{}.time(k, dt); }

template <class T>
RunOutcome run_simulation(const Plan<T>& plan, const RunOptions& opt, const SampleSink<T>& sink) {
    RunOutcome out;
    const std::optional<long long> steps = step_count(plan.run.t_end, plan.run.dt);
    if (!steps) throw std::invalid_argument("run_simulation: t_end is not a whole number of steps of dt (or beyond max_steps)");
    const long long n = *steps;
    const int threads = resolve_threads(plan.run.threads, plan.particle_count(), plan.run.integrator);
    BlockedWorld<T> bw = make_blocked_world(plan, opt.record_events, threads);
    const long long every = std::max<long long>(1, opt.steps_per_sample);
    State<T> sample = plan.initial;
    sink(0.0, sample);
    // The clock is read once per sample block, not per step: a process-CPU clock read
    // costs about a microsecond, which would swamp the step of a small scene. It counts
    // the CPU time of every thread of the process.
    double cpu = 0.0;
    while (bw.steps < n && !out.instability) {
        const long long chunk = std::min(every - bw.steps % every, n - bw.steps);
        const double block_start = cpu_now();
        if (!opt.keep_going) {
            out.instability = advance(bw, chunk, true, out.events);
        } else {
            for (long long j = 0; j < chunk && !out.instability && !out.stopped; ++j) {
                out.instability = advance(bw, 1, true, out.events);
                out.stopped = !opt.keep_going(bw.steps, substeps(bw));
            }
        }
        cpu += cpu_now() - block_start;
        if (!opt.keep_events) {
            out.event_count += static_cast<long long>(out.events.size());
            out.events.clear();
        }
        if (out.instability || out.stopped) break;
        gather_state(bw, sample);
        sink(step_time(bw.steps, plan.run.dt), sample);
    }
    out.steps = bw.steps;
    out.substeps = substeps(bw);
    out.cpu_seconds = cpu;
    out.threads = static_cast<std::size_t>(bw.threads);
    out.blocks = bw.size();
    out.event_count += static_cast<long long>(out.events.size());
    return out;
}

template <class T>
SampleSink<T> collect_into(Trajectory& out) {
    return [&out](double t, const State<T>& s) {
        out.t.push_back(t);
        State<double> d;
        d.x.assign(s.x.begin(), s.x.end());
        d.y.assign(s.y.begin(), s.y.end());
        d.vx.assign(s.vx.begin(), s.vx.end());
        d.vy.assign(s.vy.begin(), s.vy.end());
        out.samples.push_back(std::move(d));
    };
}

template RunOutcome run_simulation(const Plan<float>&, const RunOptions&, const SampleSink<float>&);
template RunOutcome run_simulation(const Plan<double>&, const RunOptions&, const SampleSink<double>&);
template SampleSink<float> collect_into<float>(Trajectory&);
template SampleSink<double> collect_into<double>(Trajectory&);

}  // namespace eulerlab
