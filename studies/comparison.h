// Simulator against reference on one scene at the simulator's sample times: the one
// comparison that `eulerlab compare` prints and the report draws.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "reference/compare.h"
#include "reference/reference.h"
#include "sim/run.h"
#include "sim/scene.h"
#include "sim/trajectory.h"
#include "studies/distributions.h"
#include "studies/horizon.h"

namespace eulerlab {

struct Comparison {
    Trajectory sim;                  // the simulator's samples and events (in double)
    RunOutcome sim_run;              // its cost; instability set if it went unstable
    ReferenceResult reference;       // at the same sample times
    ReferenceErrorEstimate estimate; // the reference against itself at 100x tighter tolerance
    TrajectoryError error;
    EventMatch events;
    std::size_t particles = 0;
    Horizon horizon;                     // of the simulator against the reference, 1 m
    DistributionAgreement distributions; // final x and impacts per particle, simulator against reference
};

// Runs the simulator in the scene's arithmetic, sampled every `every` steps, into `out`
// (in double, with its events). Its cpu_seconds is the calling thread's CPU time when the
// run took one thread (so other work of the process, running beside it, is not counted),
// else the process's (sim/run.h).
RunOutcome simulate_scene(const Scene& scene, long long every, Trajectory& out);

// Runs the simulator (the scene's scalar) sampled every `every` steps, then the
// reference at those times and its error estimate. Stops after the simulator when it
// went unstable (sim_run.instability set, the rest empty). Throws ReferenceFailure.
Comparison compare_scene(const Scene& scene, long long every, const ReferenceOptions& opt);

// Sample times of a run: 0, every·dt, 2·every·dt, ..., and t_end.
std::vector<double> run_sample_times(const Scene& scene, long long every);

// t,id,x_sim,y_sim,x_ref,y_ref,position_error,velocity_error (wrap-aware distances),
// for the first max_particles particles (all by default).
void write_comparison_csv(std::FILE* f, const Comparison& c, const WorldDef& world,
                          std::size_t max_particles = static_cast<std::size_t>(-1));

// Height against time (simulator points over the reference line) and the error against
// time for the first `particles` particles: reports/compare.gp into PREFIX.png/.svg,
// from PREFIX-compare.csv (written here: the rows of those particles only, one block per
// particle, blank-line separated, so that gnuplot joins each particle's samples).
// Returns the files written.
std::vector<std::string> plot_comparison(const std::string& prefix, const Comparison& c, const Scene& scene,
                                         const std::string& solver_name, int particles);

}  // namespace eulerlab
