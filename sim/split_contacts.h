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
// The contact law with an overlap tolerance (the book code's obstacles: s <= tol with
// v·n < 0, s = |p - c| - (R + r); the ground has no tolerance), as the swept test
// (sim/contacts.h) and the reference (reference/contact_resolution.h) solve it:
//  - entering the shell: the contact is at the first entry into the shell of radius
//    R + r + tol on the integrator's path; the particle is then moved along the normal in
//    to touching, |p - c| = R + r, the impulse applied there, and the rest of the sub-step
//    integrated from that point;
//  - inside the shell moving inward (v·n < 0 at a sub-step's start: spawned or wrapped
//    there, or left there by the previous step): a contact at once, moved in likewise;
//  - inside the shell moving outward (after a bounce, or a lift-off): no contact while it
//    moves out; if it turns towards the obstacle while still inside (v·n from > 0 to <= 0
//    on the integrator's own state: the reference's re-approach root), that is a contact:
//    moved in to touching, its normal speed is zero to rounding, so the rest rule below
//    decides whether it slides on the obstacle. Having left the shell, it meets it again
//    by entering it. The turn is bracketed on the pieces between the critical points of
//    the path's squared distance (each sampled at its middle and end) and narrowed on the
//    step itself; the surface R + r stays a contact too, should a sampled turn be missed;
//  - spawned inside the obstacle itself and moving out: no contact (it leaves, as in the
//    book), and the shell's rules apply from there.
// A tolerance of 0 makes the shell the surface: the same law without the move.
//
// Two surfaces at once (a notch between obstacles, or an obstacle and the ground): a
// contact that leaves the particle in another surface's shell, approaching it before or
// after the first impulse, is a contact on both, as the reference resolves it: the
// particle is put on the corner where the surfaces meet, both impulses computed from the
// same velocity and added, repeated until neither approaches (then the approaching parts
// are projected away), and the rest rule applied to each.
//
// Resting: the reference's rule (sim/rest_rule.h). A rebound slower than kRestSpeed is
// set to zero, and so is an approach slower than it (a touch, not an impact: no event); a
// particle touching a surface with a normal speed below kRestSpeed slides on it while the
// net force (plus the centripetal need of a curved surface) pushes into it: each force
// evaluation loses its inward normal part. Touching two surfaces with independent
// normals, it is held when both push, or when one pushes and sliding on it would push
// into the other (the reference's consistent pair of reactions). A particle that needs
// more than kMaxSplitContacts contacts in one step rests on the last surface for the rest
// of it (a Zeno cascade inside one step cannot loop).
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
