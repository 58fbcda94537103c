// The fixed cost model that tuning decides on (README, "tune": the cost model). A run's
// work is counted, never timed: particle-steps, right-hand-side (force) evaluations and
// contact tests of the simulator; steps, right-hand-side and root-function evaluations of
// the reference (SUNDIALS' counters). Each unit has a fixed weight in work units (wu), so
// the cheapest configuration and the budget of "10x the reference" come out the same on
// any machine under any load. The weights were set once from CPU times measured on the
// development machine (1 wu is about 1 ns there); measured CPU is reported beside the
// modelled cost, never decided on.
#pragma once

#include "reference/reference.h"
#include "sim/plan.h"
#include "sim/scene.h"

namespace eulerlab {

// Counted work of one simulator run.
struct RunWork {
    double particle_steps = 0.0;  // one particle advanced by one step (inner steps for substep, adaptive)
    double rhs_evals = 0.0;       // force evaluations of one particle
    double contact_tests = 0.0;   // one particle tested against one obstacle or the ground in one step
    IntegratorKind integrator = IntegratorKind::book;
    CollisionMode collisions = CollisionMode::discrete;
};

// The weights, in wu per unit: a least-squares fit (relative error) of the measured CPU
// of the quick tuning study's candidates (both presets, 30 particles, every integrator,
// collision mode and dt run to the end) and of its two reference runs, rounded. The
// model is within 15 % of the measured CPU for most configurations (median per
// configuration); it underestimates split collisions with rk4 (0.6x) and implicit (0.8x).
namespace cost_model {
inline constexpr double particle_step = 40.0;    // the update, wrap, events and the stability check
inline constexpr double rhs_eval = 6.5;          // gravity, drag and wind of one particle
inline constexpr double discrete_test = 1.0;     // overlap test at the step's start
inline constexpr double swept_test = 1.5;        // contact time over the step
inline constexpr double split_test = 12.0;       // the same on the integrator's own path
inline constexpr double split_rhs_eval = 55.0;   // more per force evaluation of a split step (the cut step re-integrated)
inline constexpr double adaptive_step = 110.0;   // more per inner step of adaptive (error estimate, one-particle worlds)
inline constexpr double reference_step = 1200.0; // CVODE: history update, error test, step size choice
inline constexpr double reference_rhs = 1200.0;  // one right-hand side through the solver's vectors
inline constexpr double reference_root = 600.0;  // the event functions of one particle
}  // namespace cost_model

// Force evaluations per particle per step (heun 2, rk4 4, the rest 1; substep and
// adaptive count one per inner step).
double evals_per_step(IntegratorKind k);

// The work of a run of `particles` particles, `surfaces` contact surfaces (obstacles and
// the ground), from the run's outer steps and inner steps (RunOutcome::steps, substeps).
RunWork run_work(IntegratorKind k, CollisionMode m, std::size_t particles, std::size_t surfaces, long long steps,
                 long long substeps);

// The work of a run of a plan (its integrator, contact mode, particles, obstacles and
// ground), in wu per particle per simulated second.
double plan_work_per_particle_second(const Plan<double>& plan, long long steps, long long substeps);

// The same for a fixed-step run to the plan's t_end (integrators other than substep and
// adaptive), whose steps are known before it runs.
double fixed_step_work(const Plan<double>& plan);

// In wu.
double work_units(const RunWork& w);
double work_units(const ReferenceStats& s);

}  // namespace eulerlab
