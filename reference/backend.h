// The solvers behind the reference, behind one small interface so that the hybrid
// driver (events, resting, samples) is written once. One backend object per thread: it
// owns its SUNContext (or GSL workspace) and integrates one particle segment at a time.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "reference/particle_problem.h"
#include "reference/reference.h"

namespace eulerlab {

struct Advance {
    double t = 0.0;
    std::array<double, 4> y{};   // state vector at t
    bool root = false;           // stopped at a root (else reached tout)
    std::span<const int> flags;  // per root function: nonzero if it has a root at t (the
                                 // backend's storage, valid until its next advance)
};

class Backend {
public:
    virtual ~Backend() = default;
    // (Re)initialises at (t0, y0) for the problem p (which must outlive the segment).
    virtual void start(ParticleProblem& p, double t0, const double* y0) = 0;
    // Integrates towards tout; stops at tout or at the first root before it.
    virtual Advance advance(double tout) = 0;
    // Dense output: the state at t within the last step, [step_start(), last returned t].
    virtual void state_at(double t, double* y) = 0;
    virtual double step_start() = 0;
    // Adds the solver's counters since the last call (or start) to s. Called before every
    // re-initialisation, because re-initialising resets SUNDIALS' own counters.
    virtual void collect(ReferenceStats& s) = 0;
};

struct BackendConfig {
    double rtol, atol;
    double max_step;     // s; +inf: none
    long max_steps;      // per advance
    double t_end = 0.0;  // s: the last output time (no step need go past it)
    bool dense_output = true;  // GSL: steps may pass samples (ReferenceOptions)
    int boundary_count;  // B of particle_problem.h
    int root_count;
    std::vector<int> root_directions;
    bool shells;         // the re-approach block exists (plan_has_shells)
};

std::unique_ptr<Backend> make_cvode_backend(const BackendConfig& c, bool bdf);
std::unique_ptr<Backend> make_arkode_backend(const BackendConfig& c);
std::unique_ptr<Backend> make_gsl_backend(const BackendConfig& c);

// Throws ReferenceFailure for particle p at time t: the problem's recorded failure (a
// non-finite evaluation) if there is one, else `what`.
[[noreturn]] void fail_segment(const ParticleProblem& p, double t, const std::string& what);

}  // namespace eulerlab
