// The adaptive integrator (chapter 7's step doubling around semi-implicit Euler), with one
// step size per particle: every particle runs its own sequence of steps through each outer
// step, so a particle that needs tiny steps (resting on the ground, wedged, in stiff drag)
// no longer drives everyone's step.
//
// Error: one step of h against two of h/2; their difference in position AND velocity,
// each component scaled by atol + rtol·|value| (run.adaptive_atol, run.adaptive_rtol),
// the largest of the four ratios. Semi-implicit Euler's local error scales with h² in
// both, hence h_new = 0.9 h / sqrt(err), clamped to [0.2 h, 2 h]. (The velocity alone is
// blind in free fall: constant acceleration leaves it exact while the position is not.)
// Accepted when err <= 1, or when h is at its floor dt·1e-6 (so an outer step takes at
// most 1e6 accepted steps per particle). An attempt with a discrete or swept contact (or
// a wrap) in either path is accepted as it is: a jump is not a truncation error that step
// doubling can measure, and refining towards it only shrinks h to its floor. Split
// contacts keep the error control (their paths are smooth between exact contact times).
//
// Each particle is stepped in a one-particle world of its own (its slice of the plan), so
// every stage of the step (contacts of any mode, responses, wrap) is the same code as for
// the other integrators. The first trial of an outer step is taken by all particles at
// once where enough of them start it with the whole step (sim/adaptive_step.cpp): the
// same numbers, without the stages' fixed cost per particle.
#pragma once

#include <memory>
#include <vector>

#include "sim/world.h"

namespace eulerlab {

template <class T>
struct AdaptiveParticles {
    std::vector<std::unique_ptr<Plan<T>>> plans;  // one particle each; the worlds point at them
    std::vector<World<T>> worlds;
    // The first trial taken by every particle together: its world (the outer world's plan),
    // the start and one-step states, and per particle whether it took the trial, whether
    // it met a jump, whether the trial was accepted, and its events (particle i's:
    // by_particle[first[i], first[i+1])).
    World<T> together;
    State<T> start, single;
    std::vector<unsigned char> whole, jumped, accepted;
    std::vector<std::size_t> first, fill;
    EventLog by_particle;
    long long accepted_together = 0;  // particle trials finished in the shared world (tests)
};

// One outer step of dt for every particle.
template <class T>
void adaptive_step(World<T>& w, T dt);

extern template void adaptive_step(World<float>&, float);
extern template void adaptive_step(World<double>&, double);

}  // namespace eulerlab
