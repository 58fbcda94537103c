// Cost study, part 2: work-precision through impacts. Particles (m = 1 kg, r = 0.1 m)
// between 5 and 15 m above the ground (y = 100 m, e = 0.6) with velocities uniform in
// [-5, 5]² m/s (the study's seeded generator), gravity and still-air drag, a few bounces
// each; every integrator of the Euler family, Heun and RK4 with discrete, swept and split
// contacts (the book's scheme with its own force), dt = 0.1/k. Error: max position error
// against the reference (CVODE, rtol = atol = 1e-12; below 10x its own estimate it is
// only a bound); cost: counted work per particle per simulated second in the cost model
// (studies/work_cost.h), on which the cheapest points are chosen, and beside it the
// measured CPU seconds of the stepping, the minimum of the repetitions (reported only).
#pragma once

#include <string>
#include <vector>

#include "reference/compare.h"
#include "sim/plan.h"
#include "studies/study.h"

namespace eulerlab {

struct BouncePoint {
    std::string integrator, collisions;
    double dt = 0.0;
    double error = 0.0;     // m
    double floor = 0.0;     // m: 10x the reference estimate
    double work = 0.0;      // wu per particle per simulated second (the cost model)
    double time = 0.0;      // measured s per particle per simulated second (minimum)
    bool stable = true;
    std::string label() const { return integrator + "/" + collisions; }
};

template <class A>
void fields(A& a, BouncePoint& p) {
    a(p.integrator, p.collisions, p.dt, p.error, p.floor, p.work, p.time, p.stable);
}

// The references are shared by every shard; the error runs and the timed runs are
// items of `sweep` (studies/sweep.h).
std::vector<BouncePoint> bounce_work_precision(bool quick, std::uint64_t seed, Sweep& sweep);

// A reference run as the work-precision sweeps use it: its trajectory, and 10x its own
// error estimate, below which an error is not resolved.
struct PresetTruth {
    Trajectory trajectory;
    double floor = 0.0;   // m
};

template <class A>
void fields(A& a, PresetTruth& t) { a(t.trajectory, t.floor); }

// Errors of the plan's run, sampled every `every` steps, against the truth; stable is
// false (and the errors NaN) when it went unstable or stopped early. With `first_time`:
// the run's CPU time of stepping per particle per simulated second, as a first timed
// round of interleaved_min_times, or NaN when it cannot be one (unstable, or stepping
// for less than min_seconds, which a timed measurement fills).
TrajectoryError sampled_error(const Plan<double>& plan, long long every, const Trajectory& truth, const WorldDef& world,
                              bool& stable, double min_seconds = 0.0, double* first_time = nullptr);

// CPU seconds of stepping per particle per simulated second of each plan: the minimum of
// `repeats` interleaved rounds (other processes only ever add time), every plan timed
// once per round, each measurement the mean of as many runs as fill min_seconds. Where
// first_time (one per plan, or empty) is a number, it is the plan's first round (the
// sampled run's own timing, sampled_error), and that plan is not run again for it.
std::vector<double> interleaved_min_times(const std::vector<Plan<double>>& plans, int repeats, double min_seconds,
                                          Sweep& sweep, const std::vector<double>& first_time = {});

// CSV integrator,collisions,label,dt,work_wu,error,bound,resolved,stable,time_measured_s
void write_bounce_work(std::FILE* f, const std::vector<BouncePoint>& pts);

// Per configuration: the dt and counted work (and measured time) of its cheapest point
// within 1 mm and within 1 cm, the cheapest configuration, and the work ratio of swept
// semi-implicit Euler to split RK4 (and the measured time ratio).
void add_bounce_figures(StudySummary& s, const std::vector<BouncePoint>& pts);

}  // namespace eulerlab
