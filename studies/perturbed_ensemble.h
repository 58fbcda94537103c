// The reference against itself: every particle's start moved by a tiny distance (1e-6 m
// in a direction drawn from the scene's seeded generator), the reference integrated
// again, and the separation of the two solutions followed over time. It measures how
// fast the scene itself amplifies a difference (its Lyapunov-like growth rate) and so
// which predictability horizon any integrator, however accurate, can hope for.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/reference.h"
#include "sim/scene.h"
#include "studies/growth_rate.h"
#include "studies/horizon.h"

namespace eulerlab {

struct EnsembleOptions {
    double perturbation = 1e-6;  // m: the size of every start's displacement
    double threshold = 1.0;      // m: of the horizon, and where the growth fit ends
    std::uint64_t seed = 1;      // the directions: make_rng(seed, RngStream::study)
};

struct PerturbedEnsemble {
    double perturbation = 0.0;           // m
    std::vector<double> t;               // s, the sample times
    std::vector<double> median_separation;  // m: median over particles of the separation at t[k]
    double growth_factor = 0.0;          // the largest median separation over the perturbation
    double growth_factor_time = 0.0;     // s: when it is reached
    Horizon horizon;                     // of the perturbed reference against the reference
    GrowthFit fit;                       // λ from median_separation (fit_growth_rate's rule)
    ReferenceStats stats;                // the perturbed run's cost
};

// `reference` is the plan's reference at `sample_times` (compare has it); the perturbed
// run uses the same options. Throws ReferenceFailure.
PerturbedEnsemble perturbed_ensemble(const Plan<double>& plan, const Trajectory& reference,
                                     const ReferenceOptions& opt, const EnsembleOptions& eo);

}  // namespace eulerlab
