// Split contacts (run.collisions = "split"): each particle's step is cut at its earliest
// contact within the step, found on the integrator's own path over the step, the impulse
// is applied there and the rest of the step is integrated by the same integrator, again
// and again for further contacts of the same step in time order (ground and obstacles
// together). Other particles' steps are not touched: every particle is cut on its own.
//
// Contact time: for a sub-step of length s the integrator's position is a polynomial in
// s (sim/particle_step.h), so the ground gap is a quadratic and the squared distance to
// an obstacle a quartic, whose first entry is found to adjacent doubles
// (sim/first_entry.h). Where the polynomial is only the integrator's expansion (rk4 and
// implicit with aerodynamic drag) it brackets the contact and a safeguarded secant on
// the step itself (the gap after an integrator step of s) narrows it to round-off.
//
// Resting: the reference's rule (sim/rest_rule.h). A rebound slower than kRestSpeed is
// set to zero, and so is an approach slower than it (a touch, not an impact: no event); a particle touching a surface with a normal speed below kRestSpeed slides
// on it while the net force (plus the centripetal need of a curved surface) pushes into
// it: each force evaluation loses its inward normal part. Touching two surfaces with
// independent normals, both pushing, it is held. A particle that needs more than
// kMaxSplitContacts contacts in one step rests on the last surface for the rest of it (a
// Zeno cascade inside one step cannot loop).
//
// Only the impulse response: an impact force J/h acting for "the step" has no meaning
// when the step is cut at the contact (the command line refuses split with force).
#pragma once

#include "sim/world.h"

namespace eulerlab {

inline constexpr int kMaxSplitContacts = 64;  // per particle per step

// One step of length h from time t for every particle, by integrator `kind`.
template <class T>
void split_step(World<T>& w, IntegratorKind kind, double t, T h);

extern template void split_step(World<float>&, IntegratorKind, double, float);
extern template void split_step(World<double>&, IntegratorKind, double, double);

}  // namespace eulerlab
