#include "sim/adaptive_step.h"

#include <algorithm>
#include <cmath>

#include "sim/particle_step.h"
#include "sim/step.h"

namespace eulerlab {

namespace {

template <class T>
AdaptiveParticles<T>& particles_of(World<T>& w) {
    if (!w.adaptive_particles) {
        auto a = std::make_shared<AdaptiveParticles<T>>();
        const std::size_t n = w.state.size();
        for (std::size_t i = 0; i < n; ++i) {
            a->plans.push_back(std::make_unique<Plan<T>>(slice_plan(*w.plan, i, i + 1)));
            // Events always recorded: they tell the error control that a contact happened.
            // The outer world's broadphase serves every particle of its plan (a grid is
            // built for particles at least as large, sim/world.h), so it is not built again.
            a->worlds.push_back(make_world(*a->plans.back(), true, w.grid));
        }
        w.adaptive_particles = a;
    }
    return *w.adaptive_particles;
}

template <class T>
double scaled(T a, T b, double rtol, double atol) {
    const double d = std::fabs(double(a) - double(b));
    return d / (atol + rtol * std::max(std::fabs(double(a)), std::fabs(double(b))));
}

// max over x, y, vx, vy of |one step - two half steps| / (atol + rtol |value|).
template <class T>
double error_ratio(const Kinematics<T>& a, const Kinematics<T>& b, double rtol, double atol) {
    return std::max({scaled(a.x, b.x, rtol, atol), scaled(a.y, b.y, rtol, atol), scaled(a.vx, b.vx, rtol, atol),
                     scaled(a.vy, b.vy, rtol, atol)});
}

// Particle i of a state as four numbers: the trial steps save and restore a one-particle
// world's particle without copying (and allocating) the world's arrays.
template <class T>
Kinematics<T> kinematics_at(const State<T>& s, std::size_t i) {
    return {s.x[i], s.y[i], s.vx[i], s.vy[i]};
}

template <class T>
void put_at(State<T>& s, std::size_t i, const Kinematics<T>& k) {
    s.x[i] = k.x;
    s.y[i] = k.y;
    s.vx[i] = k.vx;
    s.vy[i] = k.vy;
}

// The step-doubling rule of one outer step of dt: the run's tolerances, the step floor,
// and whether a jump (a discrete or swept contact, a wrap) is accepted as it is.
struct TrialRule {
    double rtol, atol, h_min;
    bool jumps_uncontrolled;

    TrialRule(const RunDef& run, double dt)
        : rtol(run.adaptive_rtol), atol(run.adaptive_tolerance), h_min(dt * 1e-6),
          jumps_uncontrolled(run.collisions != CollisionMode::split) {}

    template <class T>
    double error(const Kinematics<T>& single, const Kinematics<T>& halves) const {
        return error_ratio(single, halves, rtol, atol);
    }
    // Within the tolerance, at the step floor, or across a jump the error control does not measure.
    bool accepts(double err, double h, bool jumped) const {
        return err <= 1.0 || h <= h_min || (jumped && jumps_uncontrolled);
    }
};

// Whether a particle's first trial in a step of dt is the whole step: adaptive_particle's
// h = min(carried h, dt), taken as the whole remainder when within 1e-9 of it.
template <class T>
bool first_trial_is_whole(const World<T>& one, T dt) {
    const double h = std::min<double>(one.adaptive_h, dt);
    return h >= static_cast<double>(dt) * (1.0 - 1e-9);
}

// The step doubling loop of one particle's world over [w.t, w.t + dt]. Returns false when
// the particle used more than adaptive_trials_per_step trial steps (3 substeps each) in
// this one step of dt: its tolerance is not met above the step floor (sim/step.h).
template <class T>
bool adaptive_particle(World<T>& w, T dt) {
    const TrialRule rule(w.plan->run, static_cast<double>(dt));
    double done = 0.0;
    double h = std::min<double>(w.adaptive_h, dt);
    Kinematics<T> start, single;
    while (done < static_cast<double>(dt)) {
        const double remaining = static_cast<double>(dt) - done;
        if (h >= remaining * (1.0 - 1e-9)) h = remaining;
        const double t0 = w.t + done;
        const std::size_t ev0 = w.events.size();
        start = kinematics_at(w.state, 0);
        step_stages(w, IntegratorKind::symplectic, t0, static_cast<T>(h));
        single = kinematics_at(w.state, 0);
        const bool jumped_single = w.events.size() != ev0;
        w.events.resize(ev0);
        put_at(w.state, 0, start);
        const T hh = static_cast<T>(h / 2);
        step_stages(w, IntegratorKind::symplectic, t0, hh);
        step_stages(w, IntegratorKind::symplectic, t0 + h / 2, hh);
        w.substeps += 3;
        if (w.substeps > 3 * adaptive_trials_per_step) return false;
        const bool jumped = jumped_single || w.events.size() != ev0;
        const double err = rule.error(single, kinematics_at(w.state, 0));
        const double factor = err > 0.0 ? 0.9 / std::sqrt(err) : 2.0;
        const bool uncontrolled = jumped && rule.jumps_uncontrolled;
        if (rule.accepts(err, h, jumped)) {
            done += h;
            // Past a jump the error ratio says nothing about the next step: keep h.
            const double next = uncontrolled && err > 1.0 ? 1.0 : std::clamp(factor, 0.2, 2.0);
            if (h < remaining) w.adaptive_h = static_cast<T>(h * next);
            h = static_cast<double>(w.adaptive_h);
        } else {
            w.events.resize(ev0);
            put_at(w.state, 0, start);
            h = std::max(rule.h_min, h * std::clamp(factor, 0.2, 0.9));
        }
    }
    return true;
}

// The first trial of the step for every particle at once, when at least a quarter of them
// (and two) take it with the whole step dt. Those particles' trials are then one and the
// same step h = dt from the same state at the same time t0 = w.t, first of dt and then two
// of dt/2, which step_stages can take for all of them in one world: its stages treat the
// particles independently (one particle's numbers do not depend on the others', as the
// bit-identical thread blocks rely on too), so each particle gets the numbers its own
// world gives, and the events of each, in the same order (a stable split by particle of
// each stage's events in stage order). Particles whose trial was accepted are done for the
// step: a whole step accepted leaves the carried h as it is (adaptive_particle). The
// others (not whole, or rejected) are stepped in their own worlds from the start, which
// repeats a rejected trial and then goes on as before. The others' numbers in the shared
// world are thrown away; that costs less than their stages' fixed cost would save when a
// quarter of the particles take part. Returns whether the trial was taken.
template <class T>
bool first_trial_together(World<T>& w, AdaptiveParticles<T>& a, T dt) {
    const std::size_t n = w.state.size();
    a.whole.assign(n, 0);
    std::size_t whole = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (first_trial_is_whole(a.worlds[i], dt)) {
            a.whole[i] = 1;
            ++whole;
        }
    if (whole < 2 || 4 * whole < n) return false;
    if (!a.together.plan) a.together = make_world(*w.plan, true, w.grid);
    World<T>& g = a.together;
    const double h = static_cast<double>(dt);
    const TrialRule rule(w.plan->run, h);
    a.start = w.state;
    g.state = a.start;
    g.events.clear();
    step_stages(g, IntegratorKind::symplectic, w.t, dt);
    a.single = g.state;
    a.jumped.assign(n, 0);  // in the single step; the half steps' events are counted below
    for (const ImpactEvent& e : g.events) a.jumped[e.id] = 1;
    g.events.clear();
    g.state = a.start;
    const T hh = static_cast<T>(h / 2);
    step_stages(g, IntegratorKind::symplectic, w.t, hh);
    step_stages(g, IntegratorKind::symplectic, w.t + h / 2, hh);
    // The events by particle, each particle's in the order the stages gave them.
    a.first.assign(n + 1, 0);
    for (const ImpactEvent& e : g.events) ++a.first[e.id + 1];
    for (std::size_t i = 0; i < n; ++i) a.first[i + 1] += a.first[i];
    a.fill.assign(a.first.begin(), a.first.end() - 1);
    a.by_particle.resize(g.events.size());
    for (const ImpactEvent& e : g.events) a.by_particle[a.fill[e.id]++] = e;
    a.accepted.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const bool jumped = a.jumped[i] != 0 || a.first[i + 1] != a.first[i];
        const double err = rule.error(kinematics_at(a.single, i), kinematics_at(g.state, i));
        a.accepted[i] = a.whole[i] && rule.accepts(err, h, jumped);
    }
    return true;
}

}  // namespace

template <class T>
void adaptive_step(World<T>& w, T dt) {
    AdaptiveParticles<T>& a = particles_of(w);
    State<T>& s = w.state;
    const std::size_t ev0 = w.events.size();
    const bool together = first_trial_together(w, a, dt);
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (together && a.accepted[i]) {
            put_at(s, i, kinematics_at(a.together.state, i));
            w.substeps += 3;
            ++a.accepted_together;
            if (w.record_events)
                w.events.insert(w.events.end(), a.by_particle.begin() + std::ptrdiff_t(a.first[i]),
                                a.by_particle.begin() + std::ptrdiff_t(a.first[i + 1]));
            continue;
        }
        World<T>& one = a.worlds[i];
        put_at(one.state, 0, kinematics_at(s, i));
        one.t = w.t;
        one.events.clear();
        one.substeps = 0;
        const bool finished = adaptive_particle(one, dt);
        put_at(s, i, kinematics_at(one.state, 0));
        w.substeps += one.substeps;
        if (!finished) {
            w.stalled = i;
            return;
        }
        if (!w.record_events) continue;
        for (ImpactEvent e : one.events) {
            e.id = i;
            w.events.push_back(e);
        }
    }
    // Events of the step in time order, then by particle (as the other integrators give them).
    // Already in order (most steps: none or one), the stable sort would leave them as they
    // are; it is skipped because it allocates its buffer on every call.
    const auto by_time = [](const ImpactEvent& x, const ImpactEvent& y) { return x.t < y.t; };
    if (std::is_sorted(w.events.begin() + std::ptrdiff_t(ev0), w.events.end(), by_time)) return;
    std::stable_sort(w.events.begin() + std::ptrdiff_t(ev0), w.events.end(), by_time);
}

template void adaptive_step(World<float>&, float);
template void adaptive_step(World<double>&, double);

}  // namespace eulerlab
