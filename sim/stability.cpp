#include "sim/stability.h"

#include <cmath>
#include <cstdio>

#include "sim/drag_scale.h"
#include "sim/step.h"

namespace eulerlab {

// The adaptive integrator gave up (step.h, adaptive_trials_per_step).
namespace {

template <class T>
Instability stalled_run(const World<T>& w) {
    const std::size_t i = *w.stalled;
    char b[320];
    std::snprintf(b, sizeof b,
                  "the adaptive integrator used more than %lld trial steps per step of dt on average "
                  "(run.adaptive_tolerance = %g m/s needs steps down to its smallest, dt*1e-6): loosen the tolerance",
                  adaptive_trials_per_step, w.plan->run.adaptive_tolerance);
    return Instability{i, w.t, double(w.state.x[i]), double(w.state.y[i]), double(w.state.vx[i]),
                       double(w.state.vy[i]), b};
}

// Whether any particle is non-finite or beyond the bounds: one pass without branches over
// __restrict arrays (with the arrays read through the State's vectors, every iteration
// reloaded their data pointers and the && made a branch per component: no vector code).
// |v| <= bound and |x| <= bound are false for NaN.
template <class T>
bool any_unstable(std::size_t n, const T* __restrict x, const T* __restrict y, const T* __restrict vx,
                  const T* __restrict vy) {
    unsigned bad = 0;
    for (std::size_t i = 0; i < n; ++i)
        bad |= unsigned(!((std::fabs(x[i]) <= T(unstable_position)) & (std::fabs(y[i]) <= T(unstable_position)) &
                          (std::fabs(vx[i]) <= T(unstable_speed)) & (std::fabs(vy[i]) <= T(unstable_speed))));
    return bad != 0;
}

}  // namespace

template <class T>
std::optional<Instability> find_instability(const World<T>& w) {
    if (w.stalled) return stalled_run(w);
    const State<T>& s = w.state;
    const std::size_t n = s.size();
    if (!any_unstable(n, s.x.data(), s.y.data(), s.vx.data(), s.vy.data())) return std::nullopt;
    for (std::size_t i = 0; i < n; ++i) {
        const bool ok = std::fabs(s.x[i]) <= T(unstable_position) && std::fabs(s.y[i]) <= T(unstable_position) &&
                        std::fabs(s.vx[i]) <= T(unstable_speed) && std::fabs(s.vy[i]) <= T(unstable_speed);
        if (!ok) {
            Instability u;
            u.id = i;
            u.t = w.t;
            u.x = double(s.x[i]); u.y = double(s.y[i]); u.vx = double(s.vx[i]); u.vy = double(s.vy[i]);
            u.cause = likely_cause(*w.plan, i);
            return u;
        }
    }
    return std::nullopt;
}

template <class T>
std::string likely_cause(const Plan<T>& plan, std::size_t id) {
    char buf[512];
    const double dt = plan.run.dt;
    if (!plan.has_aero_drag()) {
        std::snprintf(buf, sizeof buf,
                      "no drag in the scene; look for an impact force J/dt at dt = %g s or an "
                      "overlap that the contacts cannot resolve", dt);
        return buf;
    }
    const AeroDrag<T> air = aero_drag(plan);
    const double m = double(plan.props.mass[id]);
    const double k = drag_constant_of(plan, air, id);
    const double v_eq = equilibrium_speed(plan, air, id);
    // See drag_scale.h: explicit stages need dt < m/(k v_eq).
    const double limit = m / (k * v_eq);
    if (dt > limit) {
        std::snprintf(buf, sizeof buf,
                      "dt = %g s is above the drag stability limit m/(k v) = %.4g s at the "
                      "equilibrium speed v = %.4g m/s (m = %g kg, k = %.4g kg/m); use a smaller dt, "
                      "--integrator implicit or --integrator substep", dt, limit, v_eq, m, k);
    } else {
        std::snprintf(buf, sizeof buf,
                      "dt = %g s is within the drag stability limit %.4g s at the equilibrium speed; "
                      "a speed far above it (impact force J/dt, a throw) breaks the limit m/(k|v|)",
                      dt, limit);
    }
    return buf;
}

template std::optional<Instability> find_instability(const World<float>&);
template std::optional<Instability> find_instability(const World<double>&);
template std::string likely_cause(const Plan<float>&, std::size_t);
template std::string likely_cause(const Plan<double>&, std::size_t);

}  // namespace eulerlab
