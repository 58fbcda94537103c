#include "studies/restitution_split.h"

#include <cmath>

#include "sim/plan.h"
#include "sim/step.h"
#include "sim/world.h"

namespace eulerlab {

namespace {

constexpr double G = 100.0, r = 0.1, g = 9.8, drop = 10.0, e = 0.6, dt = 0.01, t_end = 12.0;

// Time of the impact whose rebound the rest rule set to zero; when the bounces end in a
// touch instead (an approach slower than the rest speed: no event), the time of the step
// from which the ball stays on the contact line at rest (to dt). NaN if not at rest by t_end.
double rest_time(IntegratorKind k) {
    Scene s = bare_scene("restitution zeno, split");
    s.run.integrator = k;
    s.run.collisions = CollisionMode::split;
    s.run.response = ResponseMode::impulse;
    s.run.dt = dt;
    s.run.t_end = t_end;
    add_particle(s, {512.0, G + r + drop}, {0.0, 0.0});
    s.gravity = GravityDef{{0.0, -g}};
    s.ground = GroundDef{G, e};
    const Plan<double> plan = compile_plan<double>(s);
    World<double> w = make_world(plan, true);
    double resting_since = NAN;
    for (long long n = 0, steps = std::llround(t_end / dt); n < steps; ++n) {
        const double t0 = w.t;
        step(w);
        const bool resting = w.state.y[0] == G + r && w.state.vy[0] == 0.0;
        if (!resting) resting_since = NAN;
        else if (std::isnan(resting_since)) resting_since = t0;
    }
    for (const ImpactEvent& ev : w.events)
        if (ev.vn_out == 0.0) return ev.t;
    return resting_since;
}

}  // namespace

void add_split_zeno_figures(StudySummary& s) {
    const double zeno = std::sqrt(2.0 * drop / g) * (1.0 + e) / (1.0 - e);
    for (IntegratorKind k : {IntegratorKind::euler, IntegratorKind::symplectic, IntegratorKind::heun, IntegratorKind::rk4})
        s.add(std::string("zeno_rest_time_error_split_") + to_string(k), rest_time(k) - zeno, "s",
              std::string("time the bounces end (rebound below the rest speed 1e-4 m/s) minus t1 (1 + e)/(1 - e), ") +
                  to_string(k) + " with split contacts, 10 m drop, e = 0.6, dt = 0.01 s (ending in a touch without an "
                  "event: the step from which it stays at rest; NaN: not at rest by 12 s)");
}

}  // namespace eulerlab
