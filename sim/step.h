// One step of the simulator, as a fixed sequence of named stages:
//   1. contacts   discrete test and response (the book's CheckForCollisions), if the
//                 scene has a ground or obstacles and collisions are discrete;
//   2. loads      the present force stages (the book's CalcLoads), with the one-step
//                 impact force replacing them on collided particles (force response);
//   3. integrate  the integrator's free-flight update (the book's UpdateBodyEuler);
//   4. sweep      the continuous contact test over the step (swept collisions);
//   5. wrap       positions that left the window re-enter at the opposite edge;
//   6. events     contacts of stage 1 reported with their normal velocity after the step.
// substep and adaptive repeat stages 1-6 at a smaller step inside one outer step.
#pragma once

#include "sim/world.h"

namespace eulerlab {

// The adaptive integrator's budget: a run may average this many trial steps (of three
// substeps each) per outer step, counted over the run so far; beyond it the run stops
// with World::stalled set (exit 3) instead of crawling at h_min. Whatever replaces the
// shared step (per-particle steps) must keep a cap like it.
inline constexpr long long adaptive_trials_per_step = 100000;

// Advance by one outer step of plan.run.dt.
template <class T>
void step(World<T>& w);

// Stage 5 on its own (for the stage benchmarks): positions that left the window re-enter
// at the opposite edge, with a wrap event at time t when events are recorded.
template <class T>
void wrap_positions(World<T>& w, double t);

extern template void step(World<float>&);
extern template void step(World<double>&);
extern template void wrap_positions(World<float>&, double);
extern template void wrap_positions(World<double>&, double);

}  // namespace eulerlab
