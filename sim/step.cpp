#include "sim/step.h"

#include <algorithm>
#include <cmath>

#include "sim/contacts.h"
#include "sim/integrators.h"
#include "sim/run.h"
#include "sim/split_contacts.h"

namespace eulerlab {

namespace {

template <class T>
void wrap_positions(World<T>& w, double t) {
    const WorldDef& wd = w.plan->world;
    State<T>& s = w.state;
    const std::size_t n = s.size();
    // The book resets to the opposite edge (x > W -> 0, x < 0 -> W), not x - W.
    auto wrap_axis = [&](std::vector<T>& pos, const std::vector<T>& vel, T extent) {
        for (std::size_t i = 0; i < n; ++i) {
            if (pos[i] > extent) {
                pos[i] = T(0);
                if (w.record_events) w.events.push_back({t, i, EventKind::wrap, -1, double(vel[i]), double(vel[i])});
            }
            if (pos[i] < T(0)) {
                pos[i] = extent;
                if (w.record_events) w.events.push_back({t, i, EventKind::wrap, -1, double(vel[i]), double(vel[i])});
            }
        }
    };
    if (wd.wrap_x) wrap_axis(s.x, s.vx, static_cast<T>(wd.width));
    if (wd.wrap_y) wrap_axis(s.y, s.vy, static_cast<T>(wd.height));
}

// h_wide: the step in double where the scene gives it exactly (the outer step: run.dt),
// else the float step widened; the listing's impact force divides by it.
template <class T>
void full_step(World<T>& w, IntegratorKind kind, double t, T h, double h_wide) {
    const Plan<T>& p = *w.plan;
    const bool contacts = p.has_contacts();
    if (contacts && p.run.collisions == CollisionMode::split) {
        split_step(w, kind, t, h);
        if (p.world.wrap_x || p.world.wrap_y) wrap_positions(w, t + static_cast<double>(h));
        return;
    }
    const bool swept = p.run.collisions == CollisionMode::swept;
    const bool discrete = contacts && !swept;
    const bool impacts_as_forces = discrete && p.response == ResponseMode::force;
    if (discrete) discrete_contacts(w, t, h, h_wide, kind == IntegratorKind::book);
    if (swept && contacts) {
        std::copy(w.state.x.begin(), w.state.x.end(), w.scratch.x0.begin());
        std::copy(w.state.y.begin(), w.state.y.end(), w.scratch.y0.begin());
    }
    update_free_flight(w, kind, h, impacts_as_forces);
    if (swept && contacts) swept_contacts(w, t, h);
    if (p.world.wrap_x || p.world.wrap_y) wrap_positions(w, t + static_cast<double>(h));
    if (impacts_as_forces && w.record_events) finish_contact_events(w, t);
}

template <class T>
void substepped_step(World<T>& w, T dt) {
    const long long n = substep_count(w, dt);
    const T h = dt / static_cast<T>(n);
    for (long long j = 0; j < n; ++j) full_step(w, IntegratorKind::symplectic, w.t + double(j) * double(h), h, double(h));
    w.substeps += n;
}

// The largest velocity difference between a and b, and the particle that has it.
template <class T>
std::pair<double, std::size_t> max_velocity_difference(const State<T>& a, const State<T>& b) {
    double e = 0.0;
    std::size_t worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double d = std::hypot(double(a.vx[i] - b.vx[i]), double(a.vy[i] - b.vy[i]));
        if (d > e) {
            e = d;
            worst = i;
        }
    }
    return {e, worst};
}

// Step doubling around semi-implicit Euler (chapter 7): one step of h against two of
// h/2; their velocity difference estimates the local error of a first-order method,
// which scales with h², hence the rule h_new = h·sqrt(tol/err). The two-half-step
// result is kept when accepted. The step is shared by all particles (the worst sets it)
// and lands exactly on the outer step's end. No step is below h_min, accepted or not; a
// run that spends more than adaptive_trials_per_step on average stops (World::stalled).
template <class T>
void adaptive_step(World<T>& w, T dt) {
    const double tol = w.plan->run.adaptive_tolerance;
    const double h_min = static_cast<double>(dt) * 1e-6;
    const long long cap = 3 * adaptive_trials_per_step * (w.steps + 1);
    double done = 0.0;
    double h = std::min<double>(w.adaptive_h, dt);
    State<T> start = w.state, single;
    while (done < static_cast<double>(dt)) {
        const double remaining = static_cast<double>(dt) - done;
        if (h >= remaining * (1.0 - 1e-9)) h = remaining;
        const double t0 = w.t + done;
        const std::size_t ev0 = w.events.size();
        start = w.state;
        full_step(w, IntegratorKind::symplectic, t0, static_cast<T>(h), h);
        single = w.state;
        w.events.resize(ev0);
        w.state = start;
        const T hh = static_cast<T>(h / 2);
        full_step(w, IntegratorKind::symplectic, t0, hh, h / 2);
        full_step(w, IntegratorKind::symplectic, t0 + h / 2, hh, h / 2);
        w.substeps += 3;
        const auto [err, worst] = max_velocity_difference(single, w.state);
        if (w.substeps > cap) {
            w.stalled = worst;
            return;
        }
        const double factor = err > 0.0 ? 0.9 * std::sqrt(tol / err) : 2.0;
        if (err <= tol || h <= h_min) {
            done += h;
            if (h < remaining) w.adaptive_h = static_cast<T>(std::max(h_min, h * std::clamp(factor, 0.2, 2.0)));
            h = static_cast<double>(w.adaptive_h);
        } else {
            w.events.resize(ev0);
            w.state = start;
            h = std::max(h_min, h * std::clamp(factor, 0.2, 0.9));
        }
    }
}

}  // namespace

template <class T>
void step(World<T>& w) {
    const T dt = static_cast<T>(w.plan->run.dt);
    switch (w.plan->run.integrator) {
        case IntegratorKind::substep: substepped_step(w, dt); break;
        case IntegratorKind::adaptive: adaptive_step(w, dt); break;
        default: full_step(w, w.plan->run.integrator, w.t, dt, w.plan->run.dt); break;
    }
    ++w.steps;
    w.t = step_time(w.steps, w.plan->run.dt);
}

template void step(World<float>&);
template void step(World<double>&);

}  // namespace eulerlab
