// The error budget of a scene (`compare --budget`): how much of the simulator's error
// against the reference each of the book's modelling choices accounts for. Each row
// switches ONE choice of the scene as given (the baseline) and is measured against the
// same reference trajectory, so the reference is integrated once for the whole table.
//
// Obstacle scenes are chaotic (each convex bounce multiplies a difference by 2-5), so the
// 30-s maximum is set by a few unlucky particles; every row therefore also gives
// ensemble figures over particles: the median and 90th percentile of each particle's
// largest position error, and the predictability horizon, the median over particles of
// the time its error first exceeds a threshold (1 m), with its 10th and 90th percentiles
// (studies/horizon.h).
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/scene.h"
#include "sim/trajectory.h"
#include "studies/horizon.h"

namespace eulerlab {

struct BudgetRow {
    std::string name;    // baseline, impulse, keep_loads, double, swept, fine_dt
    std::string change;  // what the row switches, in words
    bool unstable = false;
    std::string instability;     // the run's message when it went unstable (figures NaN)
    double max_error = 0.0;      // m: largest position error of any particle at any sample
    double median_error = 0.0;   // m: median over particles of each particle's largest error
    double p90_error = 0.0;      // m: 90th percentile of the same
    double horizon_median = 0.0; // s: median over particles of the first time its error > threshold
                                 // (a particle that never exceeds it counts as t_end)
    double horizon_p10 = 0.0, horizon_p90 = 0.0;  // s: the 10th and 90th percentiles of the same
    std::size_t never_exceeded = 0;  // particles whose error stays within the threshold to t_end
    // 1 - row/baseline of the median, p90 and max errors: the share of the baseline's
    // error that the switch removed (negative: the switch made it worse).
    double removed_median = 0.0, removed_p90 = 0.0, removed_max = 0.0;
};

struct BudgetOptions {
    double threshold = 1.0;        // m: the horizon is the first time an error exceeds it
    // m: the reference's own error estimate. An error below 10x it is not resolved by the
    // reference: printed as "unresolved", null in the JSON, empty in the CSV (as compare's
    // own figures).
    double reference_error = 0.0;
};

struct ErrorBudget {
    std::vector<BudgetRow> rows;  // the baseline first
    double threshold = 1.0;       // m, of the horizon
    double reference_error = 0.0; // m, see BudgetOptions
    double t_end = 0.0;           // s
    std::size_t particles = 0;
};

// The budget of `scene` sampled every `every` steps against `reference` (sampled at the
// scene's sample times, run_sample_times). `baseline`, when given, is the scene's own
// run at those samples (compare already has it); otherwise it is run here. The fine-dt
// row runs at dt/100 sampled every 100·every steps: the same sample times.
ErrorBudget error_budget(const Scene& scene, long long every, const Trajectory& reference,
                         const Trajectory* baseline = nullptr, const BudgetOptions& opt = {});

// A row's horizon quantiles as a Horizon (for horizon_text: ">T" where censored).
Horizon row_horizon(const ErrorBudget& b, const BudgetRow& r);

void print_budget(std::FILE* f, const ErrorBudget& b);
// name,change,max_error,median_error,p90_error,horizon_median,horizon_p10,horizon_p90,never_exceeded,
// removed_median,removed_p90,removed_max
void write_budget_csv(std::FILE* f, const ErrorBudget& b);
nlohmann::json budget_json(const ErrorBudget& b);

}  // namespace eulerlab
