// One step of the simulator, as a fixed sequence of named stages:
//   1. contacts   discrete test and response (the book's CheckForCollisions), if the
//                 scene has a ground or obstacles and collisions are discrete;
//   2. loads      the present force stages (the book's CalcLoads), with the one-step
//                 impact force replacing them on collided particles (force response);
//   3. integrate  the integrator's free-flight update (the book's UpdateBodyEuler);
//   4. sweep      the continuous contact test over the step (swept collisions);
//   5. wrap       positions that left the window re-enter at the opposite edge;
//   6. events     contacts of stage 1 reported with their normal velocity after the step.
// substep and adaptive repeat stages 1-6 at a smaller step inside one outer step
// (adaptive: per particle, sim/adaptive_step.h). Split collisions (sim/split_contacts.h)
// replace stages 1-4 by the per-particle cut step.
#pragma once

#include "sim/world.h"

namespace eulerlab {

// The adaptive integrator's budget: one particle may take this many trial steps (of three
// substeps each) within one outer step; beyond it the run stops with World::stalled set
// (exit 3) instead of crawling at the step floor h_min = dt·1e-6 (sim/adaptive_step.h).
inline constexpr long long adaptive_trials_per_step = 100000;

// Advance by one outer step of plan.run.dt.
template <class T>
void step(World<T>& w);

// Stage 5 on its own (for the stage benchmarks): positions that left the window re-enter
// at the opposite edge, with a wrap event at time t when events are recorded.
template <class T>
void wrap_positions(World<T>& w, double t);

// Stages 1-6 once, with step h from time t, by integrator `kind` (the building block of
// the substep and adaptive integrators).
template <class T>
void step_stages(World<T>& w, IntegratorKind kind, double t, T h);

extern template void step_stages(World<float>&, IntegratorKind, double, float);
extern template void step_stages(World<double>&, IntegratorKind, double, double);
extern template void step(World<float>&);
extern template void step(World<double>&);
extern template void wrap_positions(World<float>&, double);
extern template void wrap_positions(World<double>&, double);

}  // namespace eulerlab
