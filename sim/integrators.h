// The free-flight update of one step, per integrator. Contacts have run before
// (discrete) or run after (swept); for particles that the one-step impact force acts on,
// every stage sees that force and nothing else, as in the book.
//
// Why the book's "Euler" is semi-implicit: UpdateBodyEuler adds a·dt to the velocity
// first and then moves the position with the NEW velocity (x += v_{n+1} dt). Explicit
// Euler would move with the old one. The semi-implicit (symplectic) form keeps a
// modified energy bounded for oscillations, where explicit Euler gains energy every step.
#pragma once

#include "sim/scene.h"
#include "sim/world.h"

namespace eulerlab {

template <class T>
void update_free_flight(World<T>& w, IntegratorKind kind, T h, bool impacts_as_forces);

// Number of substeps of length dt/n that keep every drag-affected particle below its
// drag time scale: h <= safety · m/(k|v_rel|). 1 when nothing limits.
template <class T>
long long substep_count(const World<T>& w, T dt);

extern template void update_free_flight(World<float>&, IntegratorKind, float, bool);
extern template void update_free_flight(World<double>&, IntegratorKind, double, bool);
extern template long long substep_count(const World<float>&, float);
extern template long long substep_count(const World<double>&, double);

}  // namespace eulerlab
