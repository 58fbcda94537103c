// Cost study, part 3: work-precision on the book's two presets. Each preset's first
// particles (6 quick, 30 full) over its own 30 s, in double: the book's scheme with its
// one-step impact force, and semi-implicit Euler, Heun and RK4 with discrete, swept and
// split contacts (impulse response), dt = 0.1/k. Error: max position error against the
// reference (CVODE, rtol 1e-10, which solves the same contact law, the book code's 1 m
// overlap shell included; below 10x its own estimate only a bound); cost: CPU seconds of
// the stepping per particle per simulated second, the minimum of the repetitions.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "studies/study.h"

namespace eulerlab {

struct PresetPoint {
    std::string preset, integrator, collisions;
    std::size_t particles = 0;
    double dt = 0.0;
    double error = 0.0, rms = 0.0;  // m
    double floor = 0.0;             // m: 10x the reference estimate
    double work = 0.0;              // wu per particle per simulated second (the cost model)
    double time = 0.0;              // measured s per particle per simulated second (minimum)
    bool stable = true;
    std::string label() const { return integrator + "/" + collisions; }
};

template <class A>
void fields(A& a, PresetPoint& p) {
    a(p.preset, p.integrator, p.collisions, p.particles, p.dt, p.error, p.rms, p.floor, p.work, p.time, p.stable);
}

// The references are shared by every shard; the error runs and the timed runs are
// items of `sweep` (studies/sweep.h).
std::vector<PresetPoint> preset_work_precision(bool quick, Sweep& sweep);

// CSV preset,integrator,collisions,label,dt,work_wu,error,rms,bound,resolved,stable,time_measured_s
void write_preset_work(std::FILE* f, const std::vector<PresetPoint>& pts);

// Per preset: the smallest error of swept and of split contacts, and the cheapest
// configuration within 1 m and within 0.1 m.
void add_preset_figures(StudySummary& s, const std::vector<PresetPoint>& pts);

}  // namespace eulerlab
