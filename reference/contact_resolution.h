// What happens at an event: the impulse law for every approaching contact, placement on
// the contact surfaces, and the resting decision (DESIGN.md §1 impacts; reference.h).
#pragma once

#include <cstddef>
#include <vector>

#include "reference/geometry.h"
#include "reference/particle_problem.h"
#include "sim/events.h"
#include "sim/plan.h"

namespace eulerlab {

// A contact counts as touching within this distance: two contacts reached within the
// root finder's time tolerance are one simultaneous impact, as the book sums impulses of
// every contact it finds in one step.
inline constexpr double kTouchDistance = 1e-9;    // m
// Normal velocities closer to zero than this are neither approaching nor separating
// (rounding of a velocity already made tangent).
inline constexpr double kApproachSpeed = 1e-12;   // m/s

struct ResolveOutcome {
    ParticleState state;
    ActiveSet active;      // contacts the particle rests or slides on from now on
    int impacts = 0;       // contacts that received an impulse
    bool fallback = false; // the impulses did not separate all contacts (wedge): inelastic projection used
};

// Resolves every touching contact of particle `id` at time t:
//  0. the contact shell (an obstacle's overlap tolerance, tol > 0): a particle within
//     r + R + tol of an obstacle's centre and approaching it (v.n < 0), or listed in
//     `shell_returns` (the driver found it turning towards the obstacle inside the shell,
//     v.n = 0 to rounding), is moved along the normal in to touching, |p - c| = r + R,
//     as the book code's p -= n s does; obstacles in index order, each from the position
//     the previous one left, as the book's loop. The impulse is then applied there;
//  1. impulses: each contact with v.n < 0 gets J = -(v.n)(e+1) / (1/m + 1/M) (ground:
//     -(v.n)(e+1) m), all computed from the same velocity and added, as the book adds the
//     impulses of the contacts it finds in one step; repeated while one still approaches
//     (a wedge, or an obstacle light enough, M < m/e, that one impulse does not separate
//     the static obstacle from the particle), up to 1000 times, then an inelastic
//     projection (and v = 0 as last resort);
//  2. placement: the particle is put exactly on the surfaces it hit or rests on, outside;
//  3. resting: a contact whose normal speed is below rest_speed gets zero normal velocity,
//     and the particle stays on it if the surface has to push (reaction N >= 0, found by
//     trying the sets of contacts in turn: none, one, two) and leaves it otherwise;
//  4. a second shell: when the velocity before the impulses or the one after steps 1-3
//     approaches an obstacle whose shell holds the particle (0 < gap <= tol; the book's
//     s <= tol with v.n < 0, at this instant), that obstacle joins the contacts, the
//     particle is put on the corner where its surface meets the one hit, and steps 1-3
//     are redone from the velocity before the impulses (a simultaneous contact, as the
//     split contacts resolve a notch). Every round adds a contact: at most one round per
//     contact, so a particle held in a notch cannot loop; it rests by the rest rule.
// `active` are the contacts the particle was on; `released` contacts are excluded from
// resting (the particle is lifting off them). Impacts are appended to `events`.
ResolveOutcome resolve_contacts(const Plan<double>& plan, std::size_t id, double t, ParticleState s,
                                const ActiveSet& active, const ActiveSet& released,
                                const std::vector<int>& shell_returns, double rest_speed, EventLog& events);

}  // namespace eulerlab
