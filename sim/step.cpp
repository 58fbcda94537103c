#include "sim/step.h"

#include <algorithm>
#include <cmath>

#include "sim/adaptive_step.h"
#include "sim/contacts.h"
#include "sim/fused_kick.h"
#include "sim/integrators.h"
#include "sim/isa.h"
#include "sim/run.h"
#include "sim/split_contacts.h"
#include "sim/wrap_lane.h"

namespace eulerlab {

namespace {

// The wrap of one axis without events (sim/wrap_lane.h). Compiled for each instruction
// set path (sim/isa.h).
template <class T>
EULERLAB_HOT_INLINE inline void wrap_kernel(std::size_t n, T extent, T* __restrict pos) {
    for (std::size_t i = 0; i < n; ++i) pos[i] = wrap_lane(pos[i], extent, T(0), extent);
}

}  // namespace

template <class T>
void wrap_positions(World<T>& w, double t) {
    const WorldDef& wd = w.plan->world;
    State<T>& s = w.state;
    const std::size_t n = s.size();
    if (!w.record_events) {
        with_active_isa([&]() EULERLAB_HOT_INLINE {
            if (wd.wrap_x) wrap_kernel(n, static_cast<T>(wd.width), s.x.data());
            if (wd.wrap_y) wrap_kernel(n, static_cast<T>(wd.height), s.y.data());
        });
        return;
    }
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

namespace {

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
    // The ground alone, no events: its test and the wrap folded into the kick.
    const bool symplectic = kind == IntegratorKind::book || kind == IntegratorKind::symplectic;
    if (impacts_as_forces && symplectic && !w.record_events && p.obstacles.size() == 0 &&
        fused_ground_kick_then_drift(w, h, h_wide, kind == IntegratorKind::book))
        return;  // the loop has wrapped the positions too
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

}  // namespace

template <class T>
void step_stages(World<T>& w, IntegratorKind kind, double t, T h) {
    full_step(w, kind, t, h, double(h));
}

template <class T>
void step(World<T>& w) {
    const T dt = static_cast<T>(w.plan->run.dt);
    switch (w.plan->run.integrator) {
        case IntegratorKind::substep: substepped_step(w, dt); break;
        case IntegratorKind::adaptive: adaptive_step(w, dt); break;
        default: full_step(w, w.plan->run.integrator, w.t, dt, w.plan->run.dt); break;
    }
    ++w.steps;
    w.t = w.clock.time(w.steps, w.plan->run.dt);
}

template void step_stages(World<float>&, IntegratorKind, double, float);
template void step_stages(World<double>&, IntegratorKind, double, double);
template void step(World<float>&);
template void step(World<double>&);
template void wrap_positions(World<float>&, double);
template void wrap_positions(World<double>&, double);

}  // namespace eulerlab
