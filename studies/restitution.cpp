// Study 4: restitution as the simulator realises it (DESIGN.md §4).
//
// One particle (m = 1 kg, r = 0.1 m) under gravity g = (0, -9.8) m/s², no drag, on the
// ground y = 100 m or onto one obstacle (R = 20 m, mass 100 kg or inf); integrator
// symplectic (the book's semi-implicit Euler without its x quirk), discrete contacts
// with either response:
//   force    the book's: J/dt for one step, every other force dropped on that step;
//   impulse  the velocity jumps by J/m at the step's start and the step goes on with
//            every force;
// and swept contacts (impulse at the exact crossing of the step's segment) where noted.
//
// Measures, each defined where it is computed:
//   1. rebound/approach ratio of the first impact against nominal e, dt and the phase
//      of the impact within a step (ground), and against e, dt, M (obstacle);
//   2. bounce heights h_{n+1}/h_n against e², time to rest against the Zeno time;
//   3. resting contact: drift and jitter of y and vy, and the share of the book's wind
//      a resting particle feels;
//   4. energy at e = 1 over about 100 bounces, as an ensemble over 16 phases of the impact
//      within the step, per integrator, collision mode and response
//      (studies/restitution_energy.h).
#include "studies/restitution.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/plan.h"
#include "sim/step.h"
#include "sim/world.h"
#include "studies/progress.h"
#include "studies/restitution_energy.h"
#include "studies/restitution_split.h"
#include "studies/study_files.h"
#include "studies/study_geometry.h"
#include "studies/sweep.h"

namespace eulerlab {

namespace {

using study_files::num;

constexpr double G = 100.0;          // m, ground
constexpr double r = 0.1;            // m, particle radius
constexpr double m = 1.0;            // kg
constexpr double gy = -9.8;          // m/s²
constexpr double g_abs = 9.8;        // m/s²
constexpr double Yc = G + r;         // m: the centre's contact line
constexpr double book_dt = 0.1;      // s
constexpr double resting_e = 0.6;   // restitution of the resting-contact runs
constexpr double fine_dt = 0.01;     // s: a tenth of the book's step, where headline figures are taken
constexpr double zeno_dt = 0.001;    // s: the step at which both responses come to rest
constexpr double ratio_drop = 5.0;   // m: drop height of the first-impact runs
constexpr double bounce_drop = 10.0; // m: drop height of the bouncing runs
constexpr double obstacle_offset = 5.0;  // m: x offset of the drop onto the obstacle
constexpr double cx = 512.0, cy = 200.0, R = 20.0;
const double inf = std::numeric_limits<double>::infinity();

// Rest rule: the first contact whose rebound height is below 1 mm. For the ideal ball
// that is the first impact whose rebound speed is below sqrt(2 g 1 mm) = 0.14 m/s.
const double rest_height = 1e-3;                                 // m
const double rest_speed = std::sqrt(2.0 * g_abs * rest_height);  // m/s

struct Contact {
    const char* name;
    CollisionMode collisions;
    ResponseMode response;
};
const Contact force_c{"force", CollisionMode::discrete, ResponseMode::force};
const Contact impulse_c{"impulse", CollisionMode::discrete, ResponseMode::impulse};
const Contact swept_c{"swept", CollisionMode::swept, ResponseMode::impulse};

bool is(const char* name, const Contact& c) { return std::string_view(name) == c.name; }

struct Sizes {
    std::vector<double> es, dts, phases;     // first-impact sweeps
    std::vector<double> zeno_es, zeno_dts;   // bouncing to rest
    long long resting_steps;
    std::vector<double> resting_dts;
    double energy_t_end;  // s
};

// {a/10, (a+1)/10, ..., b/10}, each the double nearest the decimal.
std::vector<double> tenths(int a, int b) {
    std::vector<double> v;
    for (int k = a; k <= b; ++k) v.push_back(double(k) / 10.0);
    return v;
}

// Phases 0.05, 0.15, ..., 0.95: the middle of each tenth of a step.
std::vector<double> phase_grid() {
    std::vector<double> v;
    for (int k = 0; k < 10; ++k) v.push_back(double(2 * k + 1) / 20.0);
    return v;
}

Sizes sizes_for(bool quick) {
    Sizes z;
    z.es = tenths(0, 10);
    z.energy_t_end = 300.0;  // about 105 bounces of the 10 m drop, both sizes: the runs are cheap
    if (quick) {
        z.dts = {0.001, 0.01, 0.1};
        z.phases = phase_grid();
        z.zeno_es = {0.3, 0.6, 0.9};
        z.zeno_dts = {0.001, 0.01, 0.1};
        z.resting_steps = 10000;
        z.resting_dts = {0.1};
    } else {
        z.dts = {0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1};
        z.phases = phase_grid();
        z.zeno_es = tenths(1, 9);
        z.zeno_dts = z.dts;
        z.resting_steps = 1000000;
        z.resting_dts = {0.01, 0.1};
    }
    return z;
}

bool same(double a, double b) { return std::fabs(a - b) <= 1e-12 * std::max(1.0, std::fabs(b)); }

// ------------------------------------------------------------------------ scenes, steps

Scene one_particle_scene(const Contact& c, double dt, Vec2d position, Vec2d velocity) {
    Scene s = bare_scene("restitution study");
    s.run.integrator = IntegratorKind::symplectic;
    s.run.collisions = c.collisions;
    s.run.response = c.response;
    s.run.dt = dt;
    s.run.t_end = dt;   // stepped by hand
    add_particle(s, position, velocity, m, r);
    s.gravity = GravityDef{{0.0, gy}};
    return s;
}

Scene ground_scene(const Contact& c, double dt, double e, double y0, double vy0 = 0.0) {
    Scene s = one_particle_scene(c, dt, {512.0, y0}, {0.0, vy0});
    s.ground = GroundDef{G, e};
    return s;
}

struct Snap {
    double x, y, vx, vy;
};
Snap snap(const World<double>& w) { return {w.state.x[0], w.state.y[0], w.state.vx[0], w.state.vy[0]}; }

// One contact step: the state just before and just after it, and its first event.
struct ContactStep {
    Snap before, after, earlier;   // earlier: the sample one step before `before`
    ImpactEvent event;
    double t;                      // s: start of the contact step
};

// Steps until the first step that records an event of kind `kind`; throws after max_steps.
ContactStep step_to_contact(World<double>& w, EventKind kind, long long max_steps) {
    Snap earlier = snap(w);
    for (long long k = 0; k < max_steps; ++k) {
        const Snap before = snap(w);
        const double t = w.t;
        const std::size_t ev0 = w.events.size();
        step(w);
        for (std::size_t i = ev0; i < w.events.size(); ++i)
            if (w.events[i].kind == kind) return {before, snap(w), earlier, w.events[i], t};
        earlier = before;
    }
    throw std::logic_error("restitution study: no contact within the steps allowed");
}

// ------------------------------------------------------------------ 1. first impacts

// Rebound/approach ratio of one contact, two ways.
//   event ratio  -vn_out/vn_in of the event record (CONTRACT.md "Events CSV"). Both
//                responses give e to rounding: the impulse's vn_out is the velocity
//                right after the jump, the force's is taken after the one step in which
//                J/dt acted alone.
//   arc ratio    (ground) u_out/u_in, the speeds at which the free flights before and
//                after the contact cross the contact line y = G + r, on the parabolas
//                their samples lie on (studies/study_geometry.h); u² = 2|g| h with h
//                the arc's apex above the line, so it is sqrt(h_out/h_in), the ratio
//                the motion shows and the one E* bookkeeping uses.
// What the arcs see, per contact found at a sample (y = Yc - delta, vy = -V):
//   force    snap to Yc, v = eV for one step without gravity: u_out = eV + |g|dt/2;
//   impulse  snap to Yc, v = eV, then the step's gravity: u_out = eV - |g|dt/2;
//   both     u_in² = (V + |g|dt/2)² - 2|g| delta (the sample is delta below the line).
// In semi-implicit Euler a velocity sample is the mean velocity of the step before it,
// so the arc speed at a sample is vy + g dt/2: the impulse response reflects a velocity
// half a step old and then loses one more gravity kick, the force response skips that
// kick; the snap adds delta to the height.
struct GroundRow {
    const char* response;
    double dt, e, phase_set, phase;
    double V;                  // m/s: approach speed at the sample, -vy before the contact
    double event_ratio;
    double h_in, h_out;        // m: apex of the incoming arc, rebound height after
    double u_out_model;        // m/s: the formula above (NaN where the particle does not rise)
};

double arc_ratio(const GroundRow& w) { return std::sqrt(w.h_out / w.h_in); }

// Both flights rise only when eV > |g|dt/2 (the parabola's velocity at the flight's start,
// eV - |g|dt/2, points up); otherwise there is no rebound arc to compare.
double u_out_model(const Contact& c, double e, double V, double dt) {
    const double half_kick = 0.5 * g_abs * dt;
    if (!(e * V > half_kick)) return NAN;
    return c.response == ResponseMode::force ? e * V + half_kick : e * V - half_kick;
}

// How long before the sample after a contact step its free flight began (see
// geometry::rebound_height): the force response's contact step is not free flight.
double flight_age(const Contact& c, double dt) { return c.response == ResponseMode::force ? 0.0 : dt; }

// A drop from rest timed so that the path crosses the contact line at fraction `phase`
// of a step (found at the next sample).
GroundRow first_ground_impact(const Contact& c, double dt, double e, double phase) {
    const int K = std::max(3, int(std::lround(std::sqrt(2.0 * ratio_drop / g_abs) / dt)));
    const double y0 = Yc + geometry::drop_height_for_phase(K, phase, g_abs, dt);
    const Plan<double> plan = compile_plan<double>(ground_scene(c, dt, e, y0));
    World<double> w = make_world(plan, true);
    const ContactStep cs = step_to_contact(w, EventKind::ground, K + 10);
    GroundRow row{c.name, dt, e, phase, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    // Measured phase: where the straight path from the previous sample crossed the line.
    row.phase = (cs.earlier.y - Yc) / (cs.earlier.y - cs.before.y);
    row.V = -cs.before.vy;
    row.event_ratio = -cs.event.vn_out / cs.event.vn_in;
    row.h_in = geometry::arc_apex_height(cs.before.y, cs.before.vy, Yc, gy, dt);
    row.h_out = geometry::rebound_height(cs.after.y, cs.after.vy, Yc, gy, dt, flight_age(c, dt));
    row.u_out_model = u_out_model(c, e, row.V, dt);
    return row;
}

template <class A>
void fields(A& a, GroundRow& w) {
    a(w.response, w.dt, w.e, w.phase_set, w.phase, w.V, w.event_ratio, w.h_in, w.h_out, w.u_out_model);
}

// Every (contact, dt) with its own list of runs: the items of the sweeps below.
std::vector<std::pair<const Contact*, double>> contact_dts(const std::vector<double>& dts) {
    std::vector<std::pair<const Contact*, double>> out;
    for (const Contact* c : {&force_c, &impulse_c})
        for (double dt : dts) out.emplace_back(c, dt);
    return out;
}

std::vector<GroundRow> ground_sweep(const Sizes& z, Sweep& sweep, Progress& progress) {
    const auto items = contact_dts(z.dts);
    return flatten(sweep.map<std::vector<GroundRow>>(items.size(), [&](std::size_t i) {
        std::vector<GroundRow> rows;
        for (double e : z.es)
            for (double ph : z.phases) rows.push_back(first_ground_impact(*items[i].first, items[i].second, e, ph));
        progress.tick();
        return rows;
    }));
}

// Obstacles: the event ratio against the formula. The static obstacle's finite mass
// enters the impulse, v_out·n = v_in·n (1 - (1+e)/(1 + m/M)), so the ratio is
// (1+e)/(1 + m/M) - 1, not e: a model choice (DESIGN.md §1), reported as such.
struct ObstacleRow {
    const char* response;
    double mass, dt, e, expected, vn_in, event_ratio;
};

double obstacle_expected_ratio(double e, double M) { return (1.0 + e) / (1.0 + m / M) - 1.0; }

ObstacleRow first_obstacle_impact(const Contact& c, double dt, double e, double M) {
    const double top = cy + std::sqrt((R + r) * (R + r) - obstacle_offset * obstacle_offset);
    Scene s = one_particle_scene(c, dt, {cx + obstacle_offset, top + ratio_drop}, {0.0, 0.0});
    ObstacleDef o;
    o.center = {cx, cy};
    o.radius = R;
    o.mass = M;
    o.restitution = e;
    s.obstacle.push_back(o);
    const Plan<double> plan = compile_plan<double>(s);
    World<double> w = make_world(plan, true);
    const long long max_steps = static_cast<long long>(std::ceil(3.0 / dt)) + 10;
    const ContactStep cs = step_to_contact(w, EventKind::obstacle, max_steps);
    return {c.name, M, dt, e, obstacle_expected_ratio(e, M), cs.event.vn_in, -cs.event.vn_out / cs.event.vn_in};
}

template <class A>
void fields(A& a, ObstacleRow& o) { a(o.response, o.mass, o.dt, o.e, o.expected, o.vn_in, o.event_ratio); }

std::vector<ObstacleRow> obstacle_sweep(const Sizes& z, Sweep& sweep, Progress& progress) {
    struct Item {
        const Contact* c;
        double M, dt;
    };
    std::vector<Item> items;
    for (const Contact* c : {&force_c, &impulse_c})
        for (double M : {100.0, inf})
            for (double dt : z.dts) items.push_back({c, M, dt});
    return flatten(sweep.map<std::vector<ObstacleRow>>(items.size(), [&](std::size_t i) {
        std::vector<ObstacleRow> rows;
        for (double e : z.es) rows.push_back(first_obstacle_impact(*items[i].c, items[i].dt, e, items[i].M));
        progress.tick();
        return rows;
    }));
}

// ------------------------------------------------- 2. bouncing: heights, time to rest

struct Bounce {
    double t;        // s: start of the contact step
    double h;        // m: rebound height after the contact, above the contact line
};

struct BounceRun {
    const char* response;
    double dt, e, h0;
    std::vector<Bounce> bounces;
    double rest_time = NAN;   // s: start of the first contact with a rebound below rest_height
};

// Drop from rest at bounce_drop above the contact line; every ground contact until the
// rest rule holds (rebound height below 1 mm) or t_max passes.
BounceRun bounce_to_rest(const Contact& c, double dt, double e, double t_max) {
    const Plan<double> plan = compile_plan<double>(ground_scene(c, dt, e, Yc + bounce_drop));
    World<double> w = make_world(plan, true);
    BounceRun run{c.name, dt, e, geometry::arc_apex_height(Yc + bounce_drop, 0.0, Yc, gy, dt), {}, NAN};
    while (w.t < t_max) {
        const double t = w.t;
        const std::size_t ev0 = w.events.size();
        step(w);
        if (w.events.size() == ev0) continue;
        const Snap after = snap(w);
        const double h = geometry::rebound_height(after.y, after.vy, Yc, gy, dt, flight_age(c, dt));
        run.bounces.push_back({t, h});
        if (h < rest_height) {
            run.rest_time = t;
            break;
        }
    }
    return run;
}

template <class A>
void fields(A& a, Bounce& b) { a(b.t, b.h); }

template <class A>
void fields(A& a, BounceRun& b) { a(b.response, b.dt, b.e, b.h0, b.bounces, b.rest_time); }

std::vector<BounceRun> bounce_sweep(const Sizes& z, Sweep& sweep, Progress& progress) {
    const auto items = contact_dts(z.zeno_dts);
    return flatten(sweep.map<std::vector<BounceRun>>(items.size(), [&](std::size_t i) {
        std::vector<BounceRun> runs;
        for (double e : z.zeno_es) {
            const double t_max = 2.0 * geometry::zeno_time(bounce_drop, e, g_abs) + 2.0;
            runs.push_back(bounce_to_rest(*items[i].first, items[i].second, e, t_max));
        }
        progress.tick();
        return runs;
    }));
}

// Mean rebound height of the last `count` contacts: the bounce a run that never meets
// the rest rule settles to.
double settled_height(const BounceRun& run, std::size_t count) {
    if (run.bounces.size() < count) return NAN;
    double sum = 0.0;
    for (std::size_t i = run.bounces.size() - count; i < run.bounces.size(); ++i) sum += run.bounces[i].h;
    return sum / double(count);
}

// ------------------------------------------------------------------ 3. resting contact

// Statistics of y - (G + r) and vy after every step. Jitter and offset over the second
// half of the run (after the start-up transient); drift: mean over the last tenth minus
// mean over the second tenth of the steps.
struct RestingStats {
    const char* response = "";
    double dt = 0.0;
    long long steps = 0;
    double y_min = inf, y_max = -inf, vy_min = inf, vy_max = -inf;   // second half
    double y_mean = 0, vy_mean = 0;                                   // second half
    double y_early = 0, y_late = 0, vy_early = 0, vy_late = 0;        // second / last tenth
    double contact_fraction = 0;                                      // steps with a contact / steps
    std::vector<double> t, y, vy;                                     // the first steps, for the plot
};

template <class A>
void fields(A& a, RestingStats& st) {
    a(st.response, st.dt, st.steps, st.y_min, st.y_max, st.vy_min, st.vy_max, st.y_mean, st.vy_mean, st.y_early,
      st.y_late, st.vy_early, st.vy_late, st.contact_fraction, st.t, st.y, st.vy);
}

RestingStats rest_on_ground(const Contact& c, double dt, long long steps, int keep) {
    const Plan<double> plan = compile_plan<double>(ground_scene(c, dt, resting_e, Yc));
    World<double> w = make_world(plan, true);
    RestingStats st;
    st.response = c.name;
    st.dt = dt;
    st.steps = steps;
    const long long tenth = std::max<long long>(1, steps / 10), half = steps / 2;
    long long contacts = 0;
    for (long long k = 0; k < steps; ++k) {
        const std::size_t ev0 = w.events.size();
        step(w);
        contacts += w.events.size() > ev0;
        w.events.clear();
        const double y = w.state.y[0] - Yc, vy = w.state.vy[0];
        if (k >= half) {
            st.y_min = std::min(st.y_min, y);
            st.y_max = std::max(st.y_max, y);
            st.vy_min = std::min(st.vy_min, vy);
            st.vy_max = std::max(st.vy_max, vy);
            st.y_mean += y / double(steps - half);
            st.vy_mean += vy / double(steps - half);
        }
        if (k >= tenth && k < 2 * tenth) { st.y_early += y / double(tenth); st.vy_early += vy / double(tenth); }
        if (k >= steps - tenth) { st.y_late += y / double(tenth); st.vy_late += vy / double(tenth); }
        if (k < keep) { st.t.push_back(w.t); st.y.push_back(y); st.vy.push_back(vy); }
    }
    st.contact_fraction = double(contacts) / double(steps);
    return st;
}

// x speed after 10 s under the book's wind (10 m/s: a constant force ½ρW²ACd along +x),
// resting on the ground vs in free fall (no ground). The force response drops every
// load on a contact step, the wind included.
struct WindShare {
    const char* response;
    double dt, vx_rest, vx_free;
};

template <class A>
void fields(A& a, WindShare& w) { a(w.response, w.dt, w.vx_rest, w.vx_free); }

double vx_after_wind(const Contact& c, double dt, bool with_ground) {
    Scene s = ground_scene(c, dt, resting_e, Yc);
    if (!with_ground) s.ground.reset();
    WindDef wind;
    wind.speed = 10.0;
    wind.model = WindModel::book;
    s.wind = wind;
    const Plan<double> plan = compile_plan<double>(s);
    World<double> w = make_world(plan, false);
    const long long steps = std::llround(10.0 / dt);
    for (long long k = 0; k < steps; ++k) step(w);
    return w.state.vx[0];
}

// ---------------------------------------------------------------------- tables

void write_ground(std::FILE* f, const std::vector<GroundRow>& rows) {
    std::fputs("response,dt,e,phase_set,phase,approach_speed,event_ratio,event_error,h_in,h_out,arc_ratio,"
               "arc_error,height_ratio,height_error,u_out,u_out_model\n", f);
    for (const GroundRow& w : rows) {
        const double hr = w.h_out / w.h_in, u_out = std::sqrt(2.0 * g_abs * w.h_out);
        std::fprintf(f, "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", w.response, num(w.dt).c_str(),
                     num(w.e).c_str(), num(w.phase_set).c_str(), num(w.phase).c_str(), num(w.V).c_str(),
                     num(w.event_ratio).c_str(), num(w.event_ratio - w.e).c_str(), num(w.h_in).c_str(),
                     num(w.h_out).c_str(), num(arc_ratio(w)).c_str(), num(arc_ratio(w) - w.e).c_str(),
                     num(hr).c_str(), num(hr - w.e * w.e).c_str(), num(u_out).c_str(), num(w.u_out_model).c_str());
    }
}

void write_obstacle(std::FILE* f, const std::vector<ObstacleRow>& rows) {
    std::fputs("response,mass,dt,e,expected,vn_in,event_ratio,error\n", f);
    for (const ObstacleRow& w : rows) {
        std::fprintf(f, "%s,%s,%s,%s,%s,%s,%s,%s\n", w.response, num(w.mass).c_str(), num(w.dt).c_str(),
                     num(w.e).c_str(), num(w.expected).c_str(), num(w.vn_in).c_str(), num(w.event_ratio).c_str(),
                     num(w.event_ratio - w.expected).c_str());
    }
}

// Per dt: the largest errors over e and phase of the first-impact sweeps, for the plot.
void write_dt_table(std::FILE* f, const Sizes& z, const std::vector<GroundRow>& g, const std::vector<ObstacleRow>& o) {
    std::fputs("dt,arc_force,arc_impulse,height_force,height_impulse,event_force,event_impulse,"
               "obstacle_event,arc_error_model\n", f);
    for (double dt : z.dts) {
        double af = 0, ai = 0, hf = 0, hi = 0, ef = 0, ei = 0, ob = 0, kick = 0;
        for (const GroundRow& w : g) {
            if (!same(w.dt, dt)) continue;
            const bool force = is(w.response, force_c);
            (force ? af : ai) = std::max(force ? af : ai, std::fabs(arc_ratio(w) - w.e));
            (force ? hf : hi) = std::max(force ? hf : hi, std::fabs(w.h_out / w.h_in - w.e * w.e));
            (force ? ef : ei) = std::max(force ? ef : ei, std::fabs(w.event_ratio - w.e));
            // The arc ratio's error to first order: u_in = V - g dt/2 and u_out = eV + g dt/2
            // (force; the signs swap for the impulse), so u_out/u_in - e = (1 + e) g dt/(2V).
            kick = std::max(kick, (1.0 + w.e) * 0.5 * g_abs * dt / w.V);
        }
        for (const ObstacleRow& w : o)
            if (same(w.dt, dt)) ob = std::max(ob, std::fabs(w.event_ratio - w.expected));
        std::fprintf(f, "%s,%s,%s,%s,%s,%s,%s,%s,%s\n", num(dt).c_str(), num(af).c_str(), num(ai).c_str(),
                     num(hf).c_str(), num(hi).c_str(), num(ef).c_str(), num(ei).c_str(), num(ob).c_str(),
                     num(kick).c_str());
    }
}

void write_bounces(std::FILE* f, const std::vector<BounceRun>& runs) {
    std::fputs("response,dt,e,n,t,h,h_ratio,e2,ideal_h\n", f);
    for (const BounceRun& run : runs) {
        double prev = run.h0;
        std::fprintf(f, "%s,%s,%s,0,0,%s,nan,%s,%s\n", run.response, num(run.dt).c_str(), num(run.e).c_str(),
                     num(run.h0).c_str(), num(run.e * run.e).c_str(), num(bounce_drop).c_str());
        for (std::size_t n = 0; n < run.bounces.size(); ++n) {
            const Bounce& b = run.bounces[n];
            const double ideal = bounce_drop * std::pow(run.e, 2.0 * double(n + 1));
            std::fprintf(f, "%s,%s,%s,%zu,%s,%s,%s,%s,%s\n", run.response, num(run.dt).c_str(), num(run.e).c_str(),
                         n + 1, num(b.t).c_str(), num(b.h).c_str(), num(b.h / prev).c_str(),
                         num(run.e * run.e).c_str(), num(ideal).c_str());
            prev = b.h;
        }
    }
}

void write_zeno(std::FILE* f, const std::vector<BounceRun>& runs) {
    std::fputs("response,dt,e,zeno_time,ideal_rule_time,rest_time,rest_over_zeno,ideal_rule_over_zeno,contacts\n", f);
    for (const BounceRun& run : runs) {
        const double T = geometry::zeno_time(bounce_drop, run.e, g_abs);
        const double ideal = geometry::ideal_rest_time(bounce_drop, run.e, g_abs, rest_speed);
        std::fprintf(f, "%s,%s,%s,%s,%s,%s,%s,%s,%zu\n", run.response, num(run.dt).c_str(), num(run.e).c_str(),
                     num(T).c_str(), num(ideal).c_str(), num(run.rest_time).c_str(), num(run.rest_time / T).c_str(),
                     num(ideal / T).c_str(), run.bounces.size());
    }
}

void write_resting(std::FILE* series, std::FILE* stats, const std::vector<RestingStats>& rs,
                   const std::vector<WindShare>& wind) {
    std::fputs("response,dt,t,y_minus_contact,vy\n", series);
    std::fputs("response,dt,steps,y_min,y_max,y_jitter,y_offset,y_drift,vy_min,vy_max,vy_jitter,vy_mean,vy_drift,"
               "contact_fraction,vx_rest,vx_free,wind_fraction\n", stats);
    for (std::size_t i = 0; i < rs.size(); ++i) {
        const RestingStats& s = rs[i];
        for (std::size_t k = 0; k < s.t.size(); ++k)
            std::fprintf(series, "%s,%s,%s,%s,%s\n", s.response, num(s.dt).c_str(), num(s.t[k]).c_str(),
                         num(s.y[k]).c_str(), num(s.vy[k]).c_str());
        const WindShare& ws = wind[i];
        std::fprintf(stats, "%s,%s,%lld,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", s.response, num(s.dt).c_str(),
                     s.steps, num(s.y_min).c_str(), num(s.y_max).c_str(), num(s.y_max - s.y_min).c_str(),
                     num(s.y_mean).c_str(), num(s.y_late - s.y_early).c_str(), num(s.vy_min).c_str(),
                     num(s.vy_max).c_str(), num(s.vy_max - s.vy_min).c_str(), num(s.vy_mean).c_str(),
                     num(s.vy_late - s.vy_early).c_str(), num(s.contact_fraction).c_str(), num(ws.vx_rest).c_str(),
                     num(ws.vx_free).c_str(), num(ws.vx_rest / ws.vx_free).c_str());
    }
}

// ---------------------------------------------------------------------- figures

template <class Row, class F>
double max_of(const std::vector<Row>& rows, F value) {
    double worst = 0.0;
    for (const Row& w : rows) worst = std::max(worst, value(w));
    return worst;
}

void add_ratio_figures(StudySummary& s, const std::vector<GroundRow>& g, const std::vector<ObstacleRow>& o) {
    auto ground = [&](const Contact& c, bool event, double dt_only) {
        return max_of(g, [&](const GroundRow& w) {
            if (!is(w.response, c) || (dt_only > 0.0 && !same(w.dt, dt_only))) return 0.0;
            return std::fabs((event ? w.event_ratio : arc_ratio(w)) - w.e);
        });
    };
    s.add("ground_ratio_max_error_impulse", ground(impulse_c, true, 0.0), "1",
          "max |-vn_out/vn_in of the ground events - e|, impulse response, over e, dt, phase of impact");
    s.add("ground_ratio_max_error_force", ground(force_c, true, 0.0), "1",
          "the same for the book's force response: exact too, because vn_out is taken after the one step in "
          "which J/dt acts alone (the distortion shows in the arcs, below)");
    s.add("ground_arc_ratio_max_error_force", ground(force_c, false, 0.0), "1",
          "max |u_out/u_in - e| of the force response over e, dt, phase: speeds where the free flights before and "
          "after cross the contact line, = sqrt(h_out/h_in) (5 m drop; the worst is at dt = 0.1 s)");
    s.add("ground_arc_ratio_max_error_impulse", ground(impulse_c, false, 0.0), "1",
          "the same for the impulse response");
    s.add("ground_arc_ratio_max_error_force_fine_dt", ground(force_c, false, fine_dt), "1",
          "the force response's arc ratio error at dt = 0.01 s");
    s.add("ground_arc_ratio_max_error_impulse_fine_dt", ground(impulse_c, false, fine_dt), "1",
          "the impulse response's arc ratio error at dt = 0.01 s");
    s.add("ground_arc_speed_model_error",
          max_of(g, [](const GroundRow& w) {
              if (std::isnan(w.u_out_model)) return 0.0;
              return std::fabs(std::sqrt(2.0 * g_abs * w.h_out) - w.u_out_model) / w.V;
          }),
          "1", "max |u_out - model|/V with the model u_out = eV + |g|dt/2 (force), eV - |g|dt/2 (impulse): how "
               "exactly the explanation of the distortion holds");

    auto obstacle = [&](const Contact& c, bool heavy) {
        return max_of(o, [&](const ObstacleRow& w) {
            if (!is(w.response, c) || std::isfinite(w.mass) != heavy) return 0.0;
            return std::fabs(w.event_ratio - w.expected);
        });
    };
    s.add("obstacle_m100_ratio_max_error_impulse", obstacle(impulse_c, true), "1",
          "max |event ratio - ((1+e)/(1+m/M) - 1)| against an obstacle of M = 100 kg, impulse response, over e, dt");
    s.add("obstacle_m100_ratio_max_error_force", obstacle(force_c, true), "1", "the same, force response");
    s.add("obstacle_inf_ratio_max_error_impulse", obstacle(impulse_c, false), "1",
          "max |event ratio - e| against an obstacle of infinite mass, impulse response");
    s.add("obstacle_inf_ratio_max_error_force", obstacle(force_c, false), "1", "the same, force response");
    s.add("obstacle_m100_shortfall_max",
          max_of(o, [](const ObstacleRow& w) {
              return is(w.response, impulse_c) && std::isfinite(w.mass) ? w.e - w.event_ratio : 0.0;
          }),
          "1", "model choice, not integration error: max of e - measured ratio against a static obstacle given "
               "M = 100 kg in the impulse (formula (1+e)(1 - 1/(1+m/M)), 0.0198 at e = 1)");
}

// First bounce of the 5 m drops: h_out/h_in against e², over e and the phase of impact.
void add_height_figures(StudySummary& s, const std::vector<GroundRow>& g) {
    auto worst = [&](const Contact& c, double dt) {
        return max_of(g, [&](const GroundRow& w) {
            return is(w.response, c) && same(w.dt, dt) ? std::fabs(w.h_out / w.h_in - w.e * w.e) : 0.0;
        });
    };
    s.add("bounce_height_ratio_max_error_impulse", worst(impulse_c, fine_dt), "1",
          "max |h_out/h_in - e^2| of the first bounce of a 5 m drop over e and phase, impulse, dt = 0.01 s "
          "(h: apex of the arc the samples lie on, above the contact line)");
    s.add("bounce_height_ratio_max_error_force", worst(force_c, fine_dt), "1", "the same, force response, dt = 0.01 s");
    s.add("bounce_height_ratio_max_error_impulse_book_dt", worst(impulse_c, book_dt), "1",
          "the same, impulse response, dt = 0.1 s");
    s.add("bounce_height_ratio_max_error_force_book_dt", worst(force_c, book_dt), "1",
          "the same, force response, dt = 0.1 s");
}

void add_zeno_figures(StudySummary& s, const std::vector<BounceRun>& runs) {
    // Over the runs that met the rest rule; unreached() counts the others.
    auto worst = [&](const Contact& c, double dt) {
        double w = 0.0;
        for (const BounceRun& run : runs) {
            if (!is(run.response, c) || !same(run.dt, dt) || std::isnan(run.rest_time)) continue;
            w = std::max(w, std::fabs(run.rest_time / geometry::zeno_time(bounce_drop, run.e, g_abs) - 1.0));
        }
        return w;
    };
    auto unreached = [&](const Contact& c, double dt) {
        double n = 0;
        for (const BounceRun& run : runs)
            if (is(run.response, c) && same(run.dt, dt) && std::isnan(run.rest_time)) n += 1;
        return n;
    };
    auto settled = [&](double dt, double e) {
        for (const BounceRun& run : runs)
            if (is(run.response, force_c) && same(run.dt, dt) && same(run.e, e)) return settled_height(run, 10);
        return double(NAN);
    };
    double bias = 0.0;
    for (const BounceRun& run : runs)
        bias = std::max(bias, std::fabs(geometry::ideal_rest_time(bounce_drop, run.e, g_abs, rest_speed) /
                                            geometry::zeno_time(bounce_drop, run.e, g_abs) - 1.0));
    const std::string rule = "rest = first contact whose rebound height is below 1 mm; 10 m drop; ";
    s.add("zeno_time_relative_error_impulse", worst(impulse_c, zeno_dt), "1",
          "max over e of |t_rest/T_zeno - 1|, T_zeno = t1(1+e)/(1-e), impulse, dt = 0.001 s; " + rule);
    s.add("zeno_time_relative_error_force", worst(force_c, zeno_dt), "1", "the same, force response, dt = 0.001 s");
    s.add("zeno_time_relative_error_impulse_dt_0_01", worst(impulse_c, fine_dt), "1",
          "the same, impulse response, dt = 0.01 s");
    s.add("zeno_rule_bias", bias, "1",
          "max over e of |t_rule/T_zeno - 1| for the ideal ball under the same rest rule: the part of the error "
          "that is the rule's, not the simulator's");
    s.add("rest_not_reached_fine_dt_force", unreached(force_c, fine_dt), "1",
          "number of the e values for which the force response never meets the rest rule at dt = 0.01 s "
          "(within 2 T_zeno + 2 s)");
    s.add("rest_not_reached_book_dt_force", unreached(force_c, book_dt), "1", "the same at dt = 0.1 s");
    s.add("rest_not_reached_book_dt_impulse", unreached(impulse_c, book_dt), "1",
          "the same, impulse response, dt = 0.1 s");
    s.add("force_settled_bounce_height_book_dt", settled(book_dt, 0.6), "m",
          "force response, e = 0.6, dt = 0.1 s: mean rebound height of the last 10 contacts; the snap feeds each "
          "bounce and it never rests (NaN if it did)");
}

void add_resting_figures(StudySummary& s, const std::vector<RestingStats>& rs, const std::vector<WindShare>& ws) {
    for (std::size_t i = 0; i < rs.size(); ++i) {
        const RestingStats& st = rs[i];
        if (!same(st.dt, book_dt)) continue;
        const std::string n = st.response;
        const std::string where = " (" + n + ", placed at rest on the ground, dt = 0.1 s, e = 0.6, " +
                                  std::to_string(st.steps) + " steps)";
        s.add("resting_jitter_" + n, st.y_max - st.y_min, "m",
              "peak-to-peak y over the second half of the steps" + where);
        s.add("resting_offset_" + n, st.y_mean, "m",
              "mean y - (G + r) over the second half: where the particle sits (negative: inside the ground)" + where);
        s.add("resting_drift_" + n, st.y_late - st.y_early, "m",
              "mean y over the last tenth of the steps minus over the second tenth" + where);
        s.add("resting_vy_mean_" + n, st.vy_mean, "m/s", "mean vy at step ends over the second half" + where);
        s.add("resting_vy_jitter_" + n, st.vy_max - st.vy_min, "m/s", "peak-to-peak vy over the second half" + where);
        s.add("resting_vy_drift_" + n, st.vy_late - st.vy_early, "m/s",
              "mean vy over the last tenth minus over the second tenth" + where);
        s.add("resting_wind_fraction_" + n, ws[i].vx_rest / ws[i].vx_free, "1",
              "x speed after 10 s of the book's 10 m/s wind while resting over that in free fall; the force "
              "response drops every load on a contact step" + where);
    }
}

// ---------------------------------------------------------------------- plots

void plot_all(const StudyContext& ctx, StudySummary& s) {
    const std::string dir = ctx.out_dir + "/";
    auto csv = [&](const char* name) { return gp_string(dir + name); };
    study_files::plot(ctx, s, "restitution-ratio.gp", "restitution-ratio",
                      {{"ground", csv("restitution-ground.csv")}, {"obstacle", csv("restitution-obstacle.csv")}});
    study_files::plot(ctx, s, "restitution-dt.gp", "restitution-dt", {{"data", csv("restitution-dt.csv")}});
    study_files::plot(ctx, s, "restitution-phase.gp", "restitution-phase", {{"ground", csv("restitution-ground.csv")}});
    study_files::plot(ctx, s, "restitution-bounces.gp", "restitution-bounces",
                      {{"data", csv("restitution-bounces.csv")}});
    study_files::plot(ctx, s, "restitution-zeno.gp", "restitution-zeno", {{"data", csv("restitution-zeno.csv")}});
    study_files::plot(ctx, s, "restitution-resting.gp", "restitution-resting",
                      {{"data", csv("restitution-resting.csv")}});
    study_files::plot(ctx, s, "restitution-energy.gp", "restitution-energy",
                      {{"data", csv("restitution-energy-ensembles.csv")}});
}

const char* notes =
    "Event ratio -vn_out/vn_in: e to rounding for both responses (the force response's vn_out is taken after "
    "the one step in which J/dt acts alone). Arc ratio u_out/u_in: the speeds where the free flights before and "
    "after the contact cross the contact line, on the parabolas the samples lie on (= sqrt(h_out/h_in)). A "
    "semi-implicit Euler velocity sample is the mean velocity of the step before it, so a contact found at a "
    "sample delta below the line with vy = -V has u_in^2 = (V + |g|dt/2)^2 - 2|g|delta. Force (the book): snap, "
    "v = eV for one step without gravity, u_out = eV + |g|dt/2. Impulse: snap, v = eV, then the step's gravity, "
    "u_out = eV - |g|dt/2. So in the arcs the force response errs by +(1-e)|g|dt/2 and the impulse response by "
    "-(1+e)|g|dt/2 (over V + |g|dt/2), plus the snap, which adds delta to the height. At e = 1: E* changes by "
    "+m|g|delta per contact (force) and -m|g|(V dt - delta) (impulse); once a bounce has restarted the samples on "
    "the contact line, delta = 0 at every later contact, so the force response conserves E* from then on and the "
    "impulse response loses m|g|V dt per bounce (V drops by |g|dt per bounce). "
    "E* = KE + PE + dt m (v.g)/2 is constant in flight: for v' = v + g h, p' = p + v' h, "
    "d(KE) = h m g.(v + v')/2, d(PE) = -h m g.v', d(h m v.g/2) = h^2 m |g|^2/2, which sum to zero; with "
    "g = (0, -9.8) it is KE + m 9.8 y - dt m 9.8 vy/2.";

}  // namespace

namespace {

void add_findings(StudySummary& s) {
    s.findings.push_back("Both responses give exactly the nominal rebound ratio in the impact event (largest error " +
                         s.text("ground_ratio_max_error_force", 2) + " for the book's force, " +
                         s.text("ground_ratio_max_error_impulse", 2) + " for the impulse), but the flight after it "
                         "does not: the speed ratio of the arcs before and after is off by up to " +
                         s.text("ground_arc_ratio_max_error_force") + " (force) and " +
                         s.text("ground_arc_ratio_max_error_impulse") + " (impulse) for dt up to 0.1 s, and by " +
                         s.text("ground_arc_ratio_max_error_force_fine_dt", 2) + " and " +
                         s.text("ground_arc_ratio_max_error_impulse_fine_dt", 2) + " at dt = 0.01 s.");
    s.findings.push_back("Against obstacles of mass 100 kg the rebound ratio falls short of e by up to " +
                         s.text("obstacle_m100_shortfall_max") + ", as (1 + e)/(1 + m/M) - 1 predicts: a model "
                         "choice of the book (finite mass in the impulse, obstacles that never move), not an "
                         "integration error.");
    s.findings.push_back(energy_ensemble_finding(s));
    s.findings.push_back("With split contacts at dt = 0.01 s the bounces of a 10 m drop (e = 0.6) end " +
                         s.text("zeno_rest_time_error_split_rk4") + " s from the Zeno time t1 (1 + e)/(1 - e) "
                         "with RK4 (Heun " + s.text("zeno_rest_time_error_split_heun") +
                         " s; the rest rule ends them that early, as in the reference), and " +
                         s.text("zeno_rest_time_error_split_symplectic") + " s from it with semi-implicit Euler.");
    s.findings.push_back("A particle resting on the ground under the book's force response jitters by " +
                         s.text("resting_jitter_force") + " m at dt = 0.1 s and feels " +
                         s.text("resting_wind_fraction_force") + " of the wind, because every contact step drops "
                         "all other loads.");
    // The impulse response's rest state is a fixed point: at each step's start the ball is
    // in contact and approaching, v -> -e v, then the step adds -g dt, so v = -e v - g dt
    // gives v = -g dt/(1 + e), and y = G + r + v dt after the snap.
    const double vy_fixed = -g_abs * book_dt / (1.0 + resting_e), y_fixed = vy_fixed * book_dt;
    auto fmt = [](double v, int digits) {
        char b[32];
        std::snprintf(b, sizeof b, "%.*g", digits, v);
        return std::string(b);
    };
    s.findings.push_back("With the impulse response a ball resting on the ground does not sit on it: at dt = 0.1 s "
                         "and e = 0.6 every step end finds it " + fmt(-s.value("resting_offset_impulse") * 100.0, 4) +
                         " cm inside the ground, moving at vy = " + s.text("resting_vy_mean_impulse", 4) +
                         " m/s; that is the fixed point of the step (v -> -e v at the contact, then -g dt), "
                         "vy = -g dt/(1 + e) = " + fmt(vy_fixed, 4) + " m/s and y - (G + r) = vy dt = " +
                         fmt(y_fixed * 100.0, 4) + " cm.");
    s.explanation =
        "The coefficient of restitution e is the ratio of the normal speed after an impact to the speed before it. "
        "The book applies the impulse as a force J/dt for one step and drops gravity on that step; the impulse "
        "response changes the velocity at once and keeps gravity. Both get e right in the impact itself, but the "
        "particle's position is snapped to the surface and the step's gravity is either skipped or applied after "
        "the jump, so the following flight is too high (force) or too low (impulse) by about g·dt/2 in speed. "
        "That is why bounce heights differ from e² H, why the book's particles never quite come to rest at "
        "dt = 0.1 s, and why energy drifts at e = 1. Swept collisions place the impact on the step's straight "
        "segment but throw away the rest of the step's motion, so they too change the energy, by an amount that "
        "depends on the phase of the impact in the step; split collisions cut the step at the contact on the "
        "integrator's own path and finish it with the same integrator, which keeps heun's and RK4's exactness for "
        "constant acceleration through every bounce. To choose: for convincing bounces use a small dt "
        "or swept collisions; for resting piles, a rest threshold.";
}

}  // namespace

StudySummary run_restitution_study(const StudyContext& ctx) {
    const Sizes z = sizes_for(ctx.quick);
    StudySummary s;
    Progress progress("restitution", 6LL * long(z.dts.size()) + 2LL * long(z.zeno_dts.size()) + 2);

    Sweep& sweep = *ctx.sweep;
    const std::vector<GroundRow> ground = ground_sweep(z, sweep, progress);
    const std::vector<ObstacleRow> obstacle = obstacle_sweep(z, sweep, progress);
    const std::vector<BounceRun> bounces = bounce_sweep(z, sweep, progress);

    std::vector<std::pair<const Contact*, double>> rest_items;
    for (double dt : z.resting_dts)
        for (const Contact* c : {&force_c, &impulse_c, &swept_c}) rest_items.emplace_back(c, dt);
    const std::vector<std::pair<RestingStats, WindShare>> rest_runs =
        sweep.map<std::pair<RestingStats, WindShare>>(rest_items.size(), [&](std::size_t i) {
            const auto [c, dt] = rest_items[i];
            return std::pair(rest_on_ground(*c, dt, z.resting_steps, int(std::llround(6.0 / dt))),
                             WindShare{c->name, dt, vx_after_wind(*c, dt, true), vx_after_wind(*c, dt, false)});
        });
    std::vector<RestingStats> resting;
    std::vector<WindShare> wind;
    for (const auto& [r, w] : rest_runs) {
        resting.push_back(r);
        wind.push_back(w);
    }
    progress.tick();

    const std::vector<EnergyEnsemble> energy = energy_ensembles(fine_dt, z.energy_t_end, sweep);
    progress.tick();
    if (sweep.partial()) return s;

    {
        using study_files::open_table;
        write_ground(open_table(ctx, s, "restitution-ground.csv").get(), ground);
        write_obstacle(open_table(ctx, s, "restitution-obstacle.csv").get(), obstacle);
        write_dt_table(open_table(ctx, s, "restitution-dt.csv").get(), z, ground, obstacle);
        write_bounces(open_table(ctx, s, "restitution-bounces.csv").get(), bounces);
        write_zeno(open_table(ctx, s, "restitution-zeno.csv").get(), bounces);
        write_resting(open_table(ctx, s, "restitution-resting.csv").get(),
                      open_table(ctx, s, "restitution-resting-stats.csv").get(), resting, wind);
        write_energy_ensembles(open_table(ctx, s, "restitution-energy-ensembles.csv").get(),
                               open_table(ctx, s, "restitution-energy-phases.csv").get(), energy);
    }

    add_ratio_figures(s, ground, obstacle);
    add_height_figures(s, ground);
    add_zeno_figures(s, bounces);
    add_resting_figures(s, resting, wind);
    add_energy_ensemble_figures(s, energy);
    add_split_zeno_figures(s);
    s.extra["notes"] = notes;
    s.extra["setup"] = "m = 1 kg, r = 0.1 m, g = (0, -9.8) m/s^2, no drag, ground y = 100 m, obstacle R = 20 m at "
                       "(512, 200) with the drop 5 m off its centre line; integrator symplectic";
    s.extra["rest_rule"] = "rest: the first ground contact whose rebound height (apex of the parabola the samples "
                           "after it lie on, or the sample itself when that apex is behind) is below 1 mm above the "
                           "contact line; the ideal ball under the same rule: the first impact with e^(2n) H < 1 mm";
    add_findings(s);
    plot_all(ctx, s);
    return s;
}

}  // namespace eulerlab
