// The predictability horizon of a run against another at the same samples: per particle,
// the first time its position error exceeds a threshold (1 m), summarised over particles
// by quantiles. In an obstacle scene every convex bounce multiplies a difference, so
// single trajectories part after a while whatever the integrator; the horizon says how
// long they can be trusted, the spread over particles how evenly.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sim/scene.h"
#include "sim/trajectory.h"

namespace eulerlab {

// Per-particle figures of one run against the reference at the same samples.
struct ParticleErrors {
    std::vector<double> max_error;    // m, per particle
    std::vector<double> first_exceed; // s, per particle: first sample time with error > threshold; t_end if none
};
// Wrap-aware (position_difference); throws std::invalid_argument unless the samples correspond.
ParticleErrors particle_errors(const Trajectory& run, const Trajectory& reference, const WorldDef& world,
                               double threshold);

struct Horizon {
    double threshold = 1.0;  // m
    double t_end = 0.0;      // s: a particle that never exceeds the threshold counts as t_end
    double p10 = 0.0, median = 0.0, p90 = 0.0;  // s, quantiles over particles of first_exceed
    std::size_t never_exceeded = 0, particles = 0;
    // Whether a quantile touches the particles that never exceed the threshold: it is then
    // only a lower bound (printed ">t_end").
    bool censored(double q) const;
};

// The quantile q (0.1, 0.5 or 0.9) as text, s: "%.4g", or ">t_end" when censored.
std::string horizon_text(const Horizon& h, double q);

Horizon horizon_of(const ParticleErrors& pe, double t_end, double threshold);

}  // namespace eulerlab
