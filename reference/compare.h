// Comparison of two sampled runs (simulator against reference, or reference against
// reference) at the same sample times, and the reference's own error estimate
// (CONTRACT.md, "Compare summary").
#pragma once

#include <cstddef>

#include "reference/reference.h"
#include "sim/scene.h"
#include "sim/trajectory.h"

namespace eulerlab {

struct TrajectoryError {
    double max_position_error = 0.0;    // m: max over particles and samples of |p_a - p_b|
    double rms_position_error = 0.0;    // m: root mean square of |p_a - p_b| over the same
    double final_position_error = 0.0;  // m: max over particles of |p_a - p_b| at the last sample
    double max_velocity_error = 0.0;    // m/s: max over particles and samples of |v_a - v_b|
    std::size_t samples = 0;            // particle-samples compared
};

// Both trajectories must have the same sample times (to 1e-9 s: a float run's times
// are close, not equal) and particle count; throws std::invalid_argument otherwise.
// Wrap-aware: on a wrapping axis the coordinate difference is taken modulo the world's
// size, into [-size/2, size/2] (a particle just past the edge in one run and just
// before it in the other is close, not a world apart).
TrajectoryError compare_trajectories(const Trajectory& a, const Trajectory& b, const WorldDef& world);

// The wrap-aware distance between particle i of two states (m), as compare_trajectories
// measures it.
double position_difference(const State<double>& a, const State<double>& b, std::size_t i, const WorldDef& world);

struct EventMatch {
    std::size_t impacts_a = 0, impacts_b = 0;  // ground and obstacle events
    std::size_t wraps_a = 0, wraps_b = 0;
    // Particles with a first impact in both runs, and with one in only one of them.
    std::size_t particles_matched = 0, particles_unmatched = 0;
    // |t_a - t_b| of each matched particle's first impact (s): the maximum and the mean.
    // The compare summary's first_event_time_error is the maximum.
    double first_impact_time_error_max = 0.0;
    double first_impact_time_error_mean = 0.0;
    // Matched particles whose first impact is on a different target.
    std::size_t first_target_mismatches = 0;
};

EventMatch match_events(const Trajectory& a, const Trajectory& b, std::size_t particle_count);

// The reference's error estimate: the same integration at a 100x tighter tolerance
// (rtol/100, atol/100; rtol not below 1e-14, where double rounding takes over), and the
// maximum position error between the two (m). `first` is the run at `opt`.
struct ReferenceErrorEstimate {
    double max_position_error = 0.0;  // m
    double max_velocity_error = 0.0;  // m/s
    ReferenceOptions tight;           // the options of the tighter run
    ReferenceStats tight_stats;
};

ReferenceErrorEstimate reference_error_estimate(const Plan<double>& plan, const std::vector<double>& sample_times,
                                                const ReferenceOptions& opt, const ReferenceResult& first);

}  // namespace eulerlab
