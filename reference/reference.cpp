// Small pieces of the public API: names, sample times, the automatic maximum step,
// the failure type.
#include "reference/reference.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "reference/backend.h"
#include "reference/loads.h"

namespace eulerlab {

ReferenceStats& ReferenceStats::operator+=(const ReferenceStats& o) {
    steps += o.steps;
    rhs_evals += o.rhs_evals;
    root_evals += o.root_evals;
    reinits += o.reinits;
    events += o.events;
    rhs_calls += o.rhs_calls;
    recovered += o.recovered;
    fallbacks += o.fallbacks;
    interpolated += o.interpolated;
    restarts_obstacle += o.restarts_obstacle;
    restarts_ground += o.restarts_ground;
    restarts_wrap += o.restarts_wrap;
    restarts_contacts += o.restarts_contacts;
    restarts_placed += o.restarts_placed;
    restarts_repeat_root += o.restarts_repeat_root;
    restarts_unchanged += o.restarts_unchanged;
    cpu_seconds += o.cpu_seconds;
    return *this;
}

namespace {

std::string failure_message(std::size_t particle, double t, const std::string& what) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "reference: particle %zu, t = %.17g s: ", particle, t);
    return buf + what;
}

}  // namespace

ReferenceFailure::ReferenceFailure(std::size_t particle, double t, const std::string& what)
    : std::runtime_error(failure_message(particle, t, what)), particle_(particle), time_(t), detail_(what) {}

void fail_segment(const ParticleProblem& p, double t, const std::string& what) {
    if (p.failed) throw ReferenceFailure(p.id, p.fail_t, p.fail_what + " (" + what + ")");
    throw ReferenceFailure(p.id, t, what);
}

std::vector<double> uniform_sample_times(double t_end, double dt) {
    if (!(t_end > 0.0) || !(dt > 0.0) || !std::isfinite(t_end) || !std::isfinite(dt))
        throw std::invalid_argument("uniform_sample_times: t_end and dt must be positive and finite");
    // k dt rather than a running sum: no accumulated rounding; the last sample is t_end
    // itself, and a remainder below 1e-9 dt is not a sample of its own.
    const double steps = std::ceil(t_end / dt - 1e-9);
    std::vector<double> t;
    for (long k = 0; k < static_cast<long>(steps); ++k) t.push_back(static_cast<double>(k) * dt);
    t.push_back(t_end);
    return t;
}

// An upper bound of the particle's speed over [0, t_end]: with quadratic drag the speed
// relaxes towards the terminal speed of the constant forces (relative to the air for the
// relative wind) and never exceeds max(|v0|, that); without drag it grows at most by
// |F|/m per second. Impulses with e <= 1 do not increase the speed.
double speed_bound(const Plan<double>& plan, std::size_t i, double t_end) {
    const double v0 = std::hypot(plan.initial.vx[i], plan.initial.vy[i]);
    const Force2 f = constant_force(plan, i);
    const double fc = std::hypot(f.x, f.y);
    const double k = drag_constant_of(plan, i);
    if (k > 0.0) {
        double vlim = std::sqrt(fc / k);
        if (plan.wind && plan.wind->model == WindModel::relative) vlim += plan.wind->speed;
        return std::max(v0, vlim);
    }
    return v0 + fc / plan.props.mass[i] * t_end;
}

double automatic_max_step(const Plan<double>& plan, double t_end) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (plan.obstacles.size() == 0 || plan.particle_count() == 0) return inf;
    double r_min = inf, R_min = inf, v_max = 0.0;
    for (std::size_t i = 0; i < plan.particle_count(); ++i) {
        r_min = std::min(r_min, plan.props.radius[i]);
        v_max = std::max(v_max, speed_bound(plan, i, t_end));
    }
    for (std::size_t k = 0; k < plan.obstacles.size(); ++k) R_min = std::min(R_min, plan.obstacles.radius[k]);
    if (!(v_max > 0.0)) return inf;
    // A quarter of the smallest contact radius per step: the distance to an obstacle then
    // has at most one minimum per step, which the turning-point root functions catch.
    return 0.25 * (r_min + R_min) / v_max;
}

const char* to_string(ReferenceSolver s) {
    switch (s) {
        case ReferenceSolver::cvode_adams: return "cvode_adams";
        case ReferenceSolver::cvode_bdf: return "cvode_bdf";
        case ReferenceSolver::arkode_erk: return "arkode_erk";
        case ReferenceSolver::gsl_rk8pd: return "gsl_rk8pd";
    }
    return "?";
}

std::optional<ReferenceSolver> parse_reference_solver(const std::string& s) {
    if (s == "cvode" || s == "cvode_adams") return ReferenceSolver::cvode_adams;
    if (s == "cvode_bdf") return ReferenceSolver::cvode_bdf;
    if (s == "arkode" || s == "arkode_erk") return ReferenceSolver::arkode_erk;
    if (s == "gsl" || s == "gsl_rk8pd") return ReferenceSolver::gsl_rk8pd;
    return std::nullopt;
}

}  // namespace eulerlab
