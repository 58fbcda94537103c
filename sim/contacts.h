// Contact stages of a step.
//
// Discrete (the book's CheckForCollisions, run before the loads): a particle whose
// position overlaps the ground or an obstacle and whose normal velocity approaches it
// is pushed back to the surface and given the impulse J = -(v·n)(e+1)/(1/m + 1/M).
// With the force response the impulse acts as the force n·J/h for this one step and
// every other force is dropped for the particle (the book); with the impulse response
// the velocity jumps by J/m at once and the step goes on with all forces. Impulses from
// several contacts in one step are computed from the same velocity and add up.
//
// Swept (this suite's addition): after the free-flight update, the path of each
// particle over the step is the straight segment from its start to its end position
// (exactly the path of semi-implicit Euler, whose position moves with the end-of-step
// velocity). The earliest time of impact on that segment against the ground and every
// obstacle is found, the impulse is applied there, and the rest of the step continues
// from the contact with the new velocity, so no speed can tunnel. An obstacle with an
// overlap tolerance is met where the path reaches its shell R + r + tol; the particle is
// then moved in to touching along the normal, as the listing's p -= n·s does.
#pragma once

#include "sim/world.h"

namespace eulerlab {

// Discrete test and response at the start of a step of length h starting at time t.
// h_wide is the same step in double (the listing divides by its double _TIMESTEP).
// book_quirks reproduces the listing's x "interpolation" after the ground snap.
template <class T>
void discrete_contacts(World<T>& w, double t, T h, double h_wide, bool book_quirks);

// Events of the contacts found by discrete_contacts, now that the step is complete.
template <class T>
void finish_contact_events(World<T>& w, double t);

// Continuous test over the step just integrated from (scratch.x0, scratch.y0).
template <class T>
void swept_contacts(World<T>& w, double t, T h);

extern template void discrete_contacts(World<float>&, double, float, double, bool);
extern template void discrete_contacts(World<double>&, double, double, double, bool);
extern template void finish_contact_events(World<float>&, double);
extern template void finish_contact_events(World<double>&, double);
extern template void swept_contacts(World<float>&, double, float);
extern template void swept_contacts(World<double>&, double, double);

}  // namespace eulerlab
