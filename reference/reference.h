// The reference solver: the continuous limit of the scene's model (DESIGN.md §2).
//
// Every force of the plan acts at all times (gravity, still-air drag, wind), an impact is
// an instantaneous impulse at the exact time of contact (event location) with the scene's
// impulse law, positions wrap where the world wraps. Each particle is an independent
// initial-value problem, integrated by a high-order adaptive solver (SUNDIALS CVODE or
// ARKODE, or GSL's rk8pd as an independent cross-check) between events.
//
// What the reference adds to the book's model, and why:
//  - resting contact: a rebound slower than `rest_speed` ends the bouncing; the particle
//    then slides on the surface (or rests in a corner) until the net force lifts it off.
//    Without it the Zeno sequence of ever smaller bounces never ends. The threshold and
//    the error it causes are documented at ReferenceOptions::rest_speed.
//  - the scene's contact law, in continuous time: with an obstacle's overlap tolerance
//    tol > 0 (the book code's 1 m) contact is the event |p - c| = r + R + tol while
//    approaching (or turning towards the obstacle inside that shell), and the particle is
//    then moved along the normal in to touching, |p - c| = r + R, where the impulse acts,
//    as the book code's `p -= n s` does (contact_resolution.h). tol = 0: contact on the
//    surface itself.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/plan.h"
#include "sim/rest_rule.h"
#include "sim/trajectory.h"

namespace eulerlab {

enum class ReferenceSolver {
    cvode_adams,  // CVODE, variable-order Adams-Moulton with fixed-point iteration (non-stiff)
    cvode_bdf,    // CVODE, BDF with Newton iteration and a dense linear solver
    arkode_erk,   // ARKODE ERKStep, Fehlberg 7(8) (13 stages, SUNDIALS 6.4's default order-8 table).
                  // Its embedded error estimate hits rounding at rtol 1e-12 with atol 1e-14
                  // (error test failures on smooth free flight): use rtol >= 1e-12, atol >= 1e-12.
    gsl_rk8pd,    // GSL rk8pd (Dormand-Prince 8(7)) with this library's own event location
};

struct ReferenceOptions {
    ReferenceSolver solver = ReferenceSolver::cvode_adams;
    double rtol = 1e-10;          // relative tolerance
    // Absolute tolerance, m and m/s. The solver integrates the displacement from the point
    // of the last event, not the absolute position, so that rtol applies to the motion
    // since the last bounce (a 1e-9 m bounce at y = 100 m is resolved, not lost in rtol*y).
    double atol = 1e-12;
    // Maximum step, s. 0: automatic from the geometry, so that |v| h <= 1/4 of the
    // smallest contact radius r + R (no limit without obstacles); +inf: no limit.
    double max_step = 0.0;
    // Resting threshold, m/s. A rebound whose normal speed is below it is set to zero and
    // the particle rests (slides) on the surface. Default 1e-4 m/s, because:
    //  - the smallest bounce kept has height v²/(2g) = 5.1e-10 m = 500 x atol at the default
    //    atol, so every bounce that is integrated is resolved by the solver; a threshold of
    //    1e-6 m/s would keep bounces of 5e-14 m, below atol and below the spacing of double
    //    at y = 100 m (1.4e-14 m): noise, not physics;
    //  - the error it causes is bounded: for a ball under gravity g with restitution e, the
    //    bounces dropped last 2 u/(g (1 - e)) in total, u < rest_speed the first rebound
    //    dropped, so the time of rest is early by less than 2 rest_speed / (g (1 - e))
    //    (5.1e-5 s at e = 0.6, 2.6e-5 s at e = 0.2); heights are lower by less than
    //    rest_speed²/(2g) = 5.1e-10 m; the normal velocity differs by less than rest_speed
    //    during that time, and tangential motion is unaffected without friction (with drag,
    //    |v| changes by a relative (vn/vt)²/2 < 1e-8 at vt = 1 m/s). Measured (a ball
    //    dropped from 10 m, e = 0.6): at rest 3.39e-5 s before t1 (1+e)/(1-e), 24 impacts.
    // It is a model parameter, not a tolerance: the error-estimate run keeps it.
    double rest_speed = kRestSpeed;
    long max_steps_per_sample = 1000000;  // solver steps between two outputs before failing
    long max_events = 1000000;            // events per particle before failing (never a hang)
    int threads = 1;                      // particles are independent; results do not depend on it
    // GSL only: samples inside a step are interpolated when the interpolants agree
    // (reference/hermite_dense.h), so steps need not end on them, and events are located
    // on short RK4 steps from one probe near the crossing; false: every sample ends a
    // step and every state inside a step is an rk8pd probe (the numbers before both).
    bool dense_output = true;
};

struct ReferenceStats {
    long steps = 0;         // accepted solver steps
    long rhs_evals = 0;     // right-hand side evaluations reported by the solver
    long root_evals = 0;    // root (event) function evaluations reported by the solver
                            // (ARKODE: counted by our wrapper, its counter is unreliable)
    long reinits = 0;       // re-initialisations after events and after degenerate roots
                            // (not counting particle starts)
    long events = 0;        // recorded events (impacts and wraps)
    long rhs_calls = 0;     // right-hand side calls counted by our own wrapper (cross-check)
    long recovered = 0;     // crossings found by a turning-point check, not by a sign change
    long fallbacks = 0;     // contact resolutions that needed the inelastic fallback
    long interpolated = 0;  // samples interpolated between steps (GSL's dense output), not integrated
    // The driver's re-initialisations by cause (their sum and the solvers' own recoveries
    // after a degenerate root make up `reinits`): an impact with an obstacle (with or
    // without the ground at once), with the ground alone, a wrap alone, a change of the
    // contacts held (lift-off) without an impact, a placement on a surface without either,
    // the same root again at the same time (restarted to clear the solver's root history),
    // and an event that changed neither the state nor the contacts.
    long restarts_obstacle = 0, restarts_ground = 0, restarts_wrap = 0, restarts_contacts = 0;
    long restarts_placed = 0, restarts_repeat_root = 0, restarts_unchanged = 0;
    double cpu_seconds = 0; // CPU time of the integration, summed over threads
    ReferenceStats& operator+=(const ReferenceStats& o);
};

struct ReferenceResult {
    Trajectory trajectory;
    ReferenceStats stats;
};

// A run that cannot continue (non-finite state, right-hand side or root function; a
// solver failure; an event storm). Says which particle and when.
class ReferenceFailure : public std::runtime_error {
public:
    ReferenceFailure(std::size_t particle, double t, const std::string& what);
    std::size_t particle() const { return particle_; }
    double time() const { return time_; }
    // What happened, without the particle and time (what() has them in front).
    const std::string& detail() const { return detail_; }

private:
    std::size_t particle_;
    double time_;
    std::string detail_;
};

// Integrates every particle of the plan from plan.initial, sampled at sample_times
// (increasing, t[0] = 0). Events are recorded as (t, id, kind, target, vn_in, vn_out),
// wraps as kind wrap, target -1, vn_in = vn_out = the velocity component across the
// boundary; ordered by time, then particle id. Throws ReferenceFailure (numerical) or
// std::invalid_argument (bad sample times or options).
ReferenceResult integrate_reference(const Plan<double>& plan, const std::vector<double>& sample_times,
                                    const ReferenceOptions& opt);

// Sample times 0, dt, 2 dt, ..., t_end (the last one exactly t_end).
std::vector<double> uniform_sample_times(double t_end, double dt);

// An upper bound of particle i's speed over [0, t_end] (m/s): with quadratic drag the
// speed relaxes towards the terminal speed of the constant forces and never exceeds
// max(|v0|, that); without drag it grows at most by |F|/m per second; impulses with
// e <= 1 do not increase it.
double speed_bound(const Plan<double>& plan, std::size_t i, double t_end);

// The automatic maximum step for a plan (s; +inf when nothing limits it).
double automatic_max_step(const Plan<double>& plan, double t_end);

const char* to_string(ReferenceSolver s);
// "cvode" (= cvode_adams), "cvode_adams", "cvode_bdf", "arkode" (= arkode_erk), "arkode_erk",
// "gsl" (= gsl_rk8pd), "gsl_rk8pd".
std::optional<ReferenceSolver> parse_reference_solver(const std::string& s);

}  // namespace eulerlab
