// The root functions as the SUNDIALS backends hand them to the solver: the boundary block
// and the turning-point block of particle_problem.h each merged into one function.
//
// Why: CVODE's (and ARKODE's) root finding scans every root function at every step, and
// in Debian's unoptimised build those scans were a third of CVODE Adams' time on
// book-text, with 42 functions. Merged, there are 5 (plus the re-approach block, kept
// one per boundary, when the plan has shells).
//
//   G = min over the eligible boundaries of their value (m), direction -1. It crosses
//       zero downwards exactly when the first of them does. Eligible: not masked (an
//       active contact), not already below zero at the segment start (a particle spawned
//       inside: H watches those), and
//       not a y edge while the particle is on the ground (its distance is constant);
//   T = the rate of change of the boundary that attains G (the derivative of G wherever G
//       is smooth), gated like the obstacles' turning functions: 1 while G >= the gate,
//       direction +1. Its upward zeros are the minima of G. Where the minimising boundary
//       changes, the new one is falling relative to the old (that is why it becomes the
//       minimum), so T jumps down there: never a spurious upward zero. A grazing pass of
//       any boundary that dips below zero within a step is a minimum of G below zero (or
//       G crossed zero before it), so nothing the per-boundary functions caught is lost;
//       the gate's argument (particle_problem.h) holds for G, whose rate is bounded by the
//       speed like each distance's;
//   H = the minimum over the boundaries below zero at the segment start (1 if none),
//       direction -1: its downward zero is such a boundary's next crossing after the
//       particle got out (exact with one such boundary, the only case short of a particle
//       spawned inside two obstacles), which G cannot see;
//   then the two lift-off functions, and the re-approach block unchanged.
// After a root the solver's flags are expanded to the per-function layout the driver
// reads: every eligible boundary at or below zero at the root for G, the minimising
// boundary's turning point for T, every boundary of H's at or below zero for H.
//
// A segment in free flight (no contact held, no boundary below zero at its start, inside
// no obstacle's shell) needs G and T only: H, the lift-off functions and the re-approach
// block are the constant 1 there, which never has a root, yet CVODE scans them at every
// step like the others.
// Such segments are handed the first two functions alone (merged_free_flight).
#pragma once

#include <cstddef>
#include <vector>

#include "reference/particle_problem.h"

namespace eulerlab {

int merged_root_count(int boundary_count, bool shells);
inline constexpr std::size_t kFreeFlightRoots = 2;  // G and T

// Whether the segment p starts needs only G and T.
bool merged_free_flight(const ParticleProblem& p);
std::vector<int> merged_root_directions(int boundary_count, bool shells);

// The merged functions at (t, y); false (and the failure recorded) if one is not finite.
bool particle_roots_merged(ParticleProblem& p, double t, const double* y, double* g);
// G and T alone, for a segment in free flight.
bool particle_roots_free_flight(ParticleProblem& p, double t, const double* y, double* g);

// Per-function flags (particle_problem.h's layout, size p.root_count()) from the merged
// flags of a root return at state y (all of them, or the free-flight pair).
void expand_merged_flags(const ParticleProblem& p, const double* y, const std::vector<int>& merged,
                         std::vector<int>& full);

}  // namespace eulerlab
