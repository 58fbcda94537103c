#include "sim/run.h"

#include <cmath>
#include <ctime>

#include "sim/step.h"
#include "sim/world.h"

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
    if (r < 1.0 || std::fabs(q - r) > 1e-9 * std::max(1.0, q)) return std::nullopt;
    // A count long long cannot hold (t_end = 1e300) has no step count: casting it would be
    // undefined (UBSan float-cast-overflow), 2^62 is far beyond any run anyway.
    if (!(r <= 0x1p62)) return std::nullopt;
    return static_cast<long long>(r);
}

double step_time(long long k, double dt) {
    const double inv = std::round(1.0 / dt);
    if (inv >= 1.0 && std::fabs(inv * dt - 1.0) < 1e-12) return double(k) / inv;
    return double(k) * dt;
}

template <class T>
RunOutcome run_simulation(const Plan<T>& plan, const RunOptions& opt, const SampleSink<T>& sink) {
    RunOutcome out;
    World<T> w = make_world(plan, opt.record_events);
    const long long n = step_count(plan.run.t_end, plan.run.dt).value_or(0);
    const long long every = std::max<long long>(1, opt.steps_per_sample);
    sink(0.0, w.state);
    // The clock is read once per sample block, not per step: a process-CPU clock read
    // costs about a microsecond, which would swamp the step of a small scene.
    double cpu = 0.0;
    double block_start = cpu_now();
    for (long long k = 1; k <= n; ++k) {
        step(w);
        std::optional<Instability> bad = find_instability(w);
        if (bad) {
            out.instability = std::move(bad);
            break;
        }
        if (k % every == 0 || k == n) {
            cpu += cpu_now() - block_start;
            sink(w.t, w.state);
            block_start = cpu_now();
        }
    }
    if (out.instability) cpu += cpu_now() - block_start;
    out.steps = w.steps;
    out.substeps = w.substeps;
    out.cpu_seconds = cpu;
    out.events = std::move(w.events);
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
