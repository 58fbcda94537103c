// Distribution-level agreement of two runs of one scene: where the particles end up
// (final x) and how often each one hits something (impacts per particle), compared as
// distributions over particles by the two-sample Kolmogorov-Smirnov test. After the
// predictability horizon single trajectories no longer match, but a game developer can
// still ask whether the crowd lands in the same places and bounces as often.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/trajectory.h"
#include "studies/ks_test.h"

namespace eulerlab {

struct DistributionAgreement {
    std::vector<double> final_x_a, final_x_b;  // m, each particle's x at the last sample
    std::vector<double> impacts_a, impacts_b;  // ground and obstacle impacts per particle (wraps not counted)
    // The same, counting only impacts approaching at min_speed or faster.
    std::vector<double> fast_impacts_a, fast_impacts_b;
    double min_speed = 0.0;  // m/s
    KsResult final_x, impacts, fast_impacts;
};

// Impacts (ground and obstacle events) of each of `particles` particles whose approach
// normal speed |vn_in| is at least min_speed.
std::vector<double> impacts_per_particle(const EventLog& events, std::size_t particles, double min_speed = 0.0);

// The speed below which neither run counts a bounce as one a player sees: 2·g·dt (the
// bounce then lasts 2|vn|/g < 4 steps of dt). Below it the two contact models each make
// their own artefact: the one-step impact force leaves a resting particle jittering at
// |vn| about g·dt, the reference's exact impulses run the Zeno sequence of ever smaller
// bounces down to its resting speed (1e-4 m/s). 0 without gravity.
double visible_impact_speed(double gravity, double dt);

// a: the book's run, b: the reference, with the same particles; min_speed: of the
// fast_impacts counts.
DistributionAgreement distribution_agreement(const Trajectory& a, const Trajectory& b, std::size_t particles,
                                             double min_speed);

// The empirical CDFs: six blocks (book final x, reference final x, book impacts,
// reference impacts, book fast impacts, reference fast impacts), each `value,cdf`
// sorted, blocks apart by two blank lines.
void write_distribution_csv(std::FILE* f, const DistributionAgreement& d);

// reports/compare-distribution.gp into PREFIX-distribution.png/.svg from
// PREFIX-distribution.csv (written here). Returns the files written.
std::vector<std::string> plot_distributions(const std::string& prefix, const DistributionAgreement& d,
                                            const std::string& title);

}  // namespace eulerlab
