// Force stages: each present effect is one loop over the particle arrays that adds its
// force to (fx, fy). The list is built once from the plan, so the step never tests for
// or computes an absent effect. Forces depend on velocity only (gravity and the book's
// wind are constant, drag depends on v), which is what lets the multi-stage integrators
// evaluate them on trial velocities.
#pragma once

#include <cstddef>
#include <vector>

#include "sim/plan.h"

namespace eulerlab {

template <class T>
struct ForceArgs {
    const Plan<T>* plan;
    const T* vx;
    const T* vy;
    T* fx;
    T* fy;
    std::size_t n;
};

template <class T>
using ForceStage = void (*)(const ForceArgs<T>&);

template <class T>
struct ForcePipeline {
    std::vector<ForceStage<T>> stages;   // the first one assigns, the rest add
    void run(const ForceArgs<T>& a) const {
        for (ForceStage<T> s : stages) s(a);
    }
};

// include_aero = false leaves out the velocity-dependent aerodynamic stages (still-air
// drag and relative wind): the implicit integrator solves those itself.
template <class T>
ForcePipeline<T> build_force_pipeline(const Plan<T>& plan, bool include_aero);

extern template ForcePipeline<float> build_force_pipeline(const Plan<float>&, bool);
extern template ForcePipeline<double> build_force_pipeline(const Plan<double>&, bool);

}  // namespace eulerlab
