// One particle's initial-value problem between two events: the user data the solvers
// hand to the right-hand side and to the root functions.
//
// The state vector is y = (dx, dy, vx, vy): the displacement from the segment's origin
// (the particle's position at the last event) and the velocity. Integrating the
// displacement keeps the relative tolerance meaningful for small motions (a bounce of
// 1e-9 m at y = 100 m) and lets every distance be formed without cancellation:
// gap = (origin - anchor) + displacement, the first term computed once per segment.
//
// Root functions, in this order (B = number of boundaries, see geometry.h):
//   [0, B)      boundary b: its distance (ground; obstacle: from its contact shell
//               r + R + tol, see contact_shell) or the distance to the edge (wraps); an
//               event when it crosses zero downwards (direction -1);
//   [B, 2B)     turning point of boundary b: its rate of change, a root at a minimum of
//               the distance (direction +1). A grazing pass that enters and leaves a
//               boundary within one step gives no sign change of b, but its minimum is
//               found when the step starts approaching (rate < 0): at that root the
//               driver checks b < 0 (see driver.cpp). A step that starts leaving the
//               boundary and holds a whole hop (its maximum and minimum) shows neither
//               change: GSL caps such steps (gsl_backend.cpp, hop_cap);
//   [2B, 2B+2)  lift-off from active contact j: the reaction N_j / m crossing zero
//               downwards (direction -1);
//   [2B+2, 3B+2) re-approach inside the shell of obstacle b (overlap tolerance > 0): the
//               rate of |p - c| crossing zero downwards (direction -1), a maximum of the
//               distance. A particle inside the shell (0 < |p - c| - r - R < tol, after a
//               contact put it on the surface) that turns towards the obstacle is in
//               contact again at once: the book's test s <= tol with v.n < 0 holds. It can
//               only be inside the shell at a segment start (entering it is an event), so
//               the function is enabled only for obstacles the segment starts inside of,
//               and it is 1 once the particle is outside that shell. This block exists
//               only when some obstacle has an overlap tolerance (plan_has_shells): the
//               solvers' root finding costs in proportion to the number of functions,
//               and without a tolerance these would all be the constant 1.
// A disabled root function (an active contact's own boundary, an unused lift-off slot)
// returns the constant 1, which never changes sign.
//
// An obstacle's turning-point function is gated: it is the rate only while the distance
// to that boundary is below `turning_gate` (two steps' reach, 2·v_bound·max_step), and
// the constant 1 farther out. Without the gate every obstacle a particle flies past gives
// a root (its closest approach) that the solver must locate and return at; with it only
// passes that come within two steps do. It loses no grazing pass: a pass whose minimum
// is inside the boundary (< 0) covers at least 2·reach of path inside the gate before and
// after its minimum, so a step end lies inside on each side (steps cover at most the
// reach), where the function is the rate (< 0 before, > 0 after, or 1 outside): the sign
// change brackets the true minimum. Entering the gate turns 1 into a negative rate, a
// downward change that the direction (+1) ignores.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "reference/geometry.h"
#include "sim/plan.h"

namespace eulerlab {

struct ParticleState {
    double x = 0.0, y = 0.0;    // m
    double vx = 0.0, vy = 0.0;  // m/s
};

// A boundary that is a straight line at a fixed position (the ground, a wrap edge): its
// value offset + sign * y[axis] and its rate sign * y[axis + 2], exactly boundary_value's
// and turning_value's (a - d is a + (-1) d in floating point).
struct LinearBoundary {
    int b = 0;
    int axis = 0;  // 0: x, 1: y
    double offset = 0.0, sign = 1.0;
};

struct ParticleProblem {
    const Plan<double>* plan = nullptr;
    std::size_t id = 0;
    const std::vector<Boundary>* boundaries = nullptr;

    // The segment: origin, per-boundary offsets (origin - anchor), active contacts.
    double x0 = 0.0, y0 = 0.0;
    std::vector<double> ax, ay;
    // Obstacles: |origin - c|² - rho² (0 when the segment starts on that surface), so that
    // near the origin the gap is formed as (c0 + d.(2a + d)) / (|a + d| + rho): its
    // rounding is then relative to the displacement d, not ulp(|p - c|) ~ 4e-15 m, and a
    // slow bounce (1e-4 m/s) has the right sign from its first femtosecond.
    std::vector<double> c0;
    ActiveSet active;
    std::vector<char> masked;          // boundary disabled (an active contact)
    std::vector<char> turning_masked;  // its turning-point function disabled
    std::vector<char> shell_masked;    // its re-approach function disabled
    std::vector<char> merged_out;      // left out of the merged functions (merged_roots.h)
    std::vector<int> merged_obstacles;                 // the boundaries in G: obstacles,
    std::vector<LinearBoundary> merged_lines;          // the others
    // merged_obstacles' ax, ay, shell and origin_gap, sorted by the last (nearest first).
    std::vector<double> merged_ox, merged_oy, merged_rho, merged_near;
    // Each boundary's value at the segment's origin (obstacles: |origin - c| - shell). At
    // displacement d the value is at least origin_gap - |d| (for an obstacle by the
    // triangle inequality), which rules most boundaries out cheaply.
    std::vector<double> origin_gap;
    std::vector<int> merged_inside;                    // those in H (below zero at the start)
    std::vector<double> shell;         // m, obstacle boundaries: contact_shell (r + R + tol)
    double turning_gate = std::numeric_limits<double>::infinity();  // m, see above
    bool shells = true;                // the re-approach block [2B+2, 3B+2) exists

    // Our own count of right-hand side calls, and the first non-finite evaluation.
    long rhs_calls = 0;
    long root_calls = 0;
    bool failed = false;
    double fail_t = 0.0;
    std::string fail_what;

    int boundary_count() const { return static_cast<int>(boundaries->size()); }
    int root_count() const { return (shells ? 3 : 2) * boundary_count() + 2; }
    int shell_root(int b) const { return 2 * boundary_count() + 2 + b; }
};

// max_step: the solver's largest step (s; +inf: none, and no gate).
ParticleProblem make_problem(const Plan<double>& plan, std::size_t id, const std::vector<Boundary>& boundaries,
                             double max_step, double t_end);

// Starts a segment at absolute state s with the given active contacts; y0 receives the
// initial state vector (0, 0, vx, vy).
void begin_segment(ParticleProblem& p, const ParticleState& s, const ActiveSet& active, double* y0);

ParticleState absolute_state(const ParticleProblem& p, const double* y);

// "t = ..., x = ..., y = ..., vx = ..., vy = ..." for failure messages.
std::string describe_state(double t, const ParticleState& s);

// dy/dt. Returns false (and records the failure) when the result is not finite.
bool particle_rhs(ParticleProblem& p, double t, const double* y, double* dydt);
// All root functions. Returns false (and records the failure) when one is not finite.
bool particle_roots(ParticleProblem& p, double t, const double* y, double* g);

double boundary_value(const ParticleProblem& p, int b, const double* y);
double turning_value(const ParticleProblem& p, int b, const double* y);
// Obstacle boundary b's value given dist = |p - c| (see particle_problem.cpp).
double obstacle_gap(const ParticleProblem& p, int b, const double* y, double dist);
// Boundary b's value, and its rate of change (turning_value's) in `rate`.
double boundary_and_rate(const ParticleProblem& p, int b, const double* y, double& rate);
// The two lift-off functions (1 for an unused slot).
void liftoff_values(const ParticleProblem& p, const double* y, double* g);
// False (and the failure recorded) if one of g[0..n) is not finite.
bool roots_finite(ParticleProblem& p, double t, const double* y, const double* g, int n);

// Whether some obstacle of the plan has an overlap tolerance (> 0): the root functions
// then include the re-approach block.
bool plan_has_shells(const Plan<double>& plan);

// Number of root functions and their directions for the solvers, in the order above.
int root_function_count(int boundary_count, bool shells);
std::vector<int> root_directions(int boundary_count, bool shells);

}  // namespace eulerlab
