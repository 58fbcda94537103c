// Stiff drag (see the header for k, v_eq and λ).
//
// Linear limits on the real axis. A step of the velocity's test equation q' = λ q
// multiplies a perturbation by R(z), z = λ dt: explicit Euler R = 1 + z; the book's
// semi-implicit Euler updates the velocity exactly as explicit Euler does (only the
// position update differs), so its R on the drag equation is 1 + z too; Heun
// R = 1 + z + z²/2; RK4 R = 1 + z + z²/2 + z³/6 + z⁴/24. |R| <= 1 for z in [-2, 0] for the
// first three, and down to z = -2.7853 for RK4 (the real root of R(z) = 1 besides 0), so
// dt* = 2/|λ| = m/(k v_eq) (= vt/g for gravity alone) and 1.3926 m/(k v_eq) for RK4.
//
// Beyond the limit. Under constant forces from rest the velocity stays along F0, and the
// book's step of u = q·ê / v_eq is the one-dimensional drag map
//     u' = u + (dt/dt*) (1 - u |u|),
// which depends on dt only through dt/dt*: the same ratios hold in wind and in still
// air. Its fixed point u = 1 loses stability at dt = dt* in a period doubling (the
// derivative 1 - 2 dt/dt* passes -1); what follows is measured: the scan runs every grid
// dt from rest, keeps the speeds after the transient (the bifurcation diagram), finds the
// smallest period, and marks where a run from rest leaves the simulator's bounds.
#include "studies/stability_smoke.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sim/drag_scale.h"
#include "sim/plan.h"
#include "sim/stability.h"
#include "sim/step.h"
#include "sim/world.h"
#include "studies/study_files.h"
#include "studies/text_format.h"

namespace eulerlab::stability_smoke {

namespace {

using study_files::num;
using text::fixed;
using text::fmt;

constexpr double smoke_mass = 0.001;         // kg
constexpr double smoke_radius = 0.05;        // m
constexpr double probe_perturbation = 1e-6;  // of v_eq, along ê
constexpr double scan_lo = 0.5, scan_hi = 3.0;  // the dt grid, in units of the linear limit
constexpr double refine_width = 1e-7;        // relative width a transition is located to
constexpr double period_tolerance = 1e-6;    // of v_eq: samples this close are the same point
constexpr int max_period = 16;
constexpr double book_dt = 0.1;              // s
const double nan_v = std::numeric_limits<double>::quiet_NaN();

const std::vector<IntegratorKind> limit_integrators = {IntegratorKind::book, IntegratorKind::euler,
                                                       IntegratorKind::heun, IntegratorKind::rk4};

// ------------------------------------------------------------------ the particle

struct Smoke {
    std::string name;
    Scene scene;               // one smoke particle, at rest unless thrown
    double k = 0, m = 0;       // kg/m, kg
    double v_eq = 0;           // m/s: the equilibrium speed relative to the air
    double ex = 0, ey = 0;     // ê: direction of F0, that of the relative equilibrium velocity
    double eq_vx = 0, eq_vy = 0;  // m/s: the equilibrium velocity, w + v_eq ê
    double wx = 0, wy = 0;     // m/s: the air's velocity (relative wind), else 0
};

enum class Wind { none, book, relative };

Smoke make_smoke(const std::string& name, Wind wind, Vec2d velocity) {
    Smoke s;
    s.name = name;
    s.scene = bare_scene("stability study");
    add_particle(s.scene, {512.0, 743.0}, velocity, smoke_mass, smoke_radius);
    s.scene.gravity = GravityDef{{0.0, -9.8}};
    s.scene.drag = DragDef{};
    if (wind != Wind::none) {
        s.scene.wind = WindDef{};  // 10 m/s along +x
        s.scene.wind->model = wind == Wind::book ? WindModel::book : WindModel::relative;
    }
    s.scene.run.dt = book_dt;
    s.scene.run.t_end = book_dt;
    const Plan<double> plan = compile_plan<double>(s.scene);
    const AeroDrag<double> air = aero_drag(plan);
    s.m = plan.props.mass[0];
    s.k = drag_constant_of(plan, air, 0);
    s.v_eq = equilibrium_speed(plan, air, 0);
    double fx = s.m * plan.gravity->gx, fy = s.m * plan.gravity->gy;
    if (wind == Wind::book) { fx += plan.wind->force[0] * plan.wind->dir_x; fy += plan.wind->force[0] * plan.wind->dir_y; }
    s.ex = fx / std::hypot(fx, fy);
    s.ey = fy / std::hypot(fx, fy);
    s.wx = air.wx;
    s.wy = air.wy;
    s.eq_vx = s.wx + s.v_eq * s.ex;
    s.eq_vy = s.wy + s.v_eq * s.ey;
    return s;
}

// RK4's real-axis stability bound: R(z) = 1 has the root z = 0 and the root of
// 1 + z/2 + z²/6 + z³/24 = 0 (a cubic with one real root, in [-3, -2.5]); bisection.
double rk4_real_axis_bound() {
    auto q = [](double z) { return 1.0 + z / 2.0 + z * z / 6.0 + z * z * z / 24.0; };
    double lo = -3.0, hi = -2.5;  // q(-3) < 0 < q(-2.5)
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (q(mid) < 0.0 ? lo : hi) = mid;
    }
    return -0.5 * (lo + hi);
}

double stiff_rate(const Smoke& s) { return 2.0 * s.k * s.v_eq / s.m; }  // |λ|, 1/s

// Linear prediction dt* = |z*| / |λ|.
double predicted_limit(const Smoke& s, IntegratorKind kind) {
    return (kind == IntegratorKind::rk4 ? rk4_real_axis_bound() : 2.0) / stiff_rate(s);
}

// |R(z)| of the one-stage (explicit Euler = the book's velocity update), Heun and RK4 steps.
double r_euler(double z) { return std::fabs(1.0 + z); }
double r_heun(double z) { return std::fabs(1.0 + z + z * z / 2.0); }
double r_rk4(double z) { return std::fabs(1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0); }

// The world refers to its plan, which must outlive it.
Plan<double> smoke_plan(const Smoke& s, IntegratorKind kind, double dt, Vec2d velocity) {
    Scene sc = s.scene;
    sc.run.integrator = kind;
    sc.run.dt = dt;
    sc.run.t_end = dt;  // stepped by hand
    sc.particle[0].velocity = velocity;
    return compile_plan<double>(sc);
}

// A perturbation of probe_perturbation·v_eq along ê decays over the probe.
bool perturbation_decays(const Smoke& s, IntegratorKind kind, double dt, long long steps) {
    const double d0 = probe_perturbation * s.v_eq;
    const Plan<double> plan = smoke_plan(s, kind, dt, {s.eq_vx + d0 * s.ex, s.eq_vy + d0 * s.ey});
    World<double> w = make_world(plan, false);
    for (long long k = 0; k < steps; ++k) {
        step(w);
        if (find_instability(w)) return false;
    }
    return std::hypot(w.state.vx[0] - s.eq_vx, w.state.vy[0] - s.eq_vy) < d0;
}

// A run from rest: whether it stays within the simulator's bounds, and the last samples
// of u = (v - w)·ê / v_eq.
struct FromRest {
    bool bounded = true;
    std::vector<double> u;
};

FromRest from_rest(const Smoke& s, IntegratorKind kind, double dt, long long steps, int keep) {
    const Plan<double> plan = smoke_plan(s, kind, dt, {0.0, 0.0});
    World<double> w = make_world(plan, false);
    FromRest r;
    for (long long k = 0; k < steps; ++k) {
        step(w);
        if (find_instability(w)) {
            r.bounded = false;
            r.u.clear();
            return r;
        }
        if (k >= steps - keep)
            r.u.push_back(((w.state.vx[0] - s.wx) * s.ex + (w.state.vy[0] - s.wy) * s.ey) / s.v_eq);
    }
    return r;
}

// Smallest p <= max_period with u[n + p] = u[n] (within the tolerance) over the samples;
// 0 when there is none (aperiodic, or a period too long to tell).
int period_of(const std::vector<double>& u) {
    for (int p = 1; p <= max_period && std::size_t(2 * p) <= u.size(); ++p) {
        bool same = true;
        for (std::size_t n = 0; n + std::size_t(p) < u.size() && same; ++n)
            same = std::fabs(u[n + std::size_t(p)] - u[n]) < period_tolerance;
        if (same) return p;
    }
    return 0;
}

// ------------------------------------------------------------------ scans

struct ScanPoint {
    double dt = 0;
    bool decays = false;   // the equilibrium's perturbation decays
    bool bounded = false;  // a run from rest stays bounded
    int period = 0;        // of the attractor from rest (bounded runs)
    std::vector<double> u;
};

// A change of a criterion between neighbouring grid points, located by bisection
// between them: below is the last dt on the side of the smaller dt, above the first on
// the other side.
struct Transition {
    double below = nan_v, above = nan_v;
    bool stable_below = true;
};

struct Scan {
    const Smoke* smoke = nullptr;
    IntegratorKind kind{};
    double predicted = nan_v;           // s: the linear limit dt*
    double unit = nan_v;                // s: dt* of one-stage schemes, the grid's unit
    std::vector<ScanPoint> pts;
    std::vector<Transition> equilibrium, rest;
    double first_loss(const std::vector<Transition>& ts) const {  // first stable -> unstable, from below
        for (const Transition& t : ts)
            if (t.stable_below) return t.below;
        return nan_v;
    }
};

std::vector<Transition> transitions(const std::vector<ScanPoint>& pts, bool ScanPoint::*flag,
                                    const std::function<bool(double)>& stable) {
    std::vector<Transition> out;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        if (pts[i].*flag == pts[i + 1].*flag) continue;
        Transition t;
        t.stable_below = pts[i].*flag;
        double lo = pts[i].dt, hi = pts[i + 1].dt;
        while (hi - lo > refine_width * lo) {
            const double mid = 0.5 * (lo + hi);
            (stable(mid) == t.stable_below ? lo : hi) = mid;
        }
        t.below = lo;
        t.above = hi;
        out.push_back(t);
    }
    return out;
}

Scan scan(const Smoke& s, IntegratorKind kind, const Sizes& z) {
    Scan sc;
    sc.smoke = &s;
    sc.kind = kind;
    sc.predicted = predicted_limit(s, kind);
    sc.unit = predicted_limit(s, IntegratorKind::book);
    for (int i = 0; i < z.scan_points; ++i) {
        ScanPoint p;
        p.dt = sc.unit * (scan_lo + (scan_hi - scan_lo) * double(i) / double(z.scan_points - 1));
        p.decays = perturbation_decays(s, kind, p.dt, z.probe_steps);
        FromRest r = from_rest(s, kind, p.dt, z.from_rest_steps, z.attractor_samples);
        p.bounded = r.bounded;
        p.period = r.bounded ? period_of(r.u) : 0;
        p.u = std::move(r.u);
        sc.pts.push_back(std::move(p));
    }
    sc.equilibrium = transitions(sc.pts, &ScanPoint::decays,
                                 [&](double dt) { return perturbation_decays(s, kind, dt, z.probe_steps); });
    sc.rest = transitions(sc.pts, &ScanPoint::bounded,
                          [&](double dt) { return from_rest(s, kind, dt, z.from_rest_steps, 0).bounded; });
    return sc;
}

template <class A>
void fields(A& a, ScanPoint& p) { a(p.dt, p.decays, p.bounded, p.period, p.u); }

template <class A>
void fields(A& a, Transition& t) { a(t.below, t.above, t.stable_below); }

// Without the smoke it was made for: the caller points it back at its own.
template <class A>
void fields(A& a, Scan& s) { a(s.kind, s.predicted, s.unit, s.pts, s.equilibrium, s.rest); }

const Scan* find_scan(const std::vector<Scan>& ss, const std::string& scene, IntegratorKind kind) {
    for (const Scan& s : ss)
        if (s.smoke->name == scene && s.kind == kind) return &s;
    return nullptr;
}

// First grid dt (from below, among bounded runs) whose attractor is not of a period
// dividing `p`: where the cascade has passed period p. NaN when no grid point is.
double onset_beyond_period(const Scan& sc, int p) {
    for (const ScanPoint& q : sc.pts)
        if (q.bounded && (q.period == 0 || p % q.period != 0)) return q.dt;
    return nan_v;
}

// ------------------------------------------------------------------ whole runs

// A whole smoke run at one dt: speed over time, the largest speed against the physical
// bound max(|v0|, v_eq) (drag relaxes the speed monotonically towards v_eq from either
// side), the final velocity against the equilibrium, and the instability if any.
struct SmokeRun {
    std::string scene, integrator;
    double dt = 0;
    bool stable = true;
    double max_speed_ratio = 0;     // max |v| / max(|v0|, v_eq)
    double final_error = nan_v;     // |v(T) - v_eq ê - w| / v_eq
    double unstable_t = nan_v;
    std::string cause;
    std::vector<std::pair<double, double>> speed;  // (t, |v|/v_eq) at every outer step
};

SmokeRun smoke_run(const Smoke& s, IntegratorKind kind, double dt, double t_end) {
    const Plan<double> plan = smoke_plan(s, kind, dt, s.scene.particle[0].velocity);
    World<double> w = make_world(plan, false);
    SmokeRun r;
    r.scene = s.name;
    r.integrator = to_string(kind);
    r.dt = dt;
    const double bound = std::max(std::hypot(w.state.vx[0], w.state.vy[0]), s.v_eq);
    r.speed.push_back({0.0, std::hypot(w.state.vx[0], w.state.vy[0]) / s.v_eq});
    const long long n = std::llround(t_end / dt);
    for (long long k = 0; k < n; ++k) {
        step(w);
        const double v = std::hypot(w.state.vx[0], w.state.vy[0]);
        if (const std::optional<Instability> bad = find_instability(w)) {
            // The state that broke the bounds still shows where the run was heading.
            if (std::isfinite(v)) r.speed.push_back({w.t, v / s.v_eq});
            r.stable = false;
            r.unstable_t = bad->t;
            r.cause = bad->cause;
            r.max_speed_ratio = std::numeric_limits<double>::infinity();
            return r;
        }
        r.max_speed_ratio = std::max(r.max_speed_ratio, v / bound);
        r.speed.push_back({w.t, v / s.v_eq});
    }
    r.final_error = std::hypot(w.state.vx[0] - s.eq_vx, w.state.vy[0] - s.eq_vy) / s.v_eq;
    return r;
}

template <class A>
void fields(A& a, SmokeRun& r) {
    a(r.scene, r.integrator, r.dt, r.stable, r.max_speed_ratio, r.final_error, r.unstable_t, r.cause, r.speed);
}

std::vector<SmokeRun> stable_option_runs(const std::vector<Smoke>& smokes, const Sizes& z, Sweep& sweep,
                                         Progress& progress) {
    struct Item {
        const Smoke* s;
        IntegratorKind kind;
        double dt;
    };
    std::vector<Item> items;
    for (const Smoke& s : smokes) {
        if (s.name != "smoke_wind" && s.name != "smoke_thrown") continue;
        for (IntegratorKind kind : {IntegratorKind::book, IntegratorKind::euler, IntegratorKind::heun,
                                    IntegratorKind::rk4, IntegratorKind::implicit, IntegratorKind::substep})
            for (double dt : {book_dt, 1.0}) items.push_back({&s, kind, dt});
    }
    std::vector<SmokeRun> out = sweep.map<SmokeRun>(items.size(), [&](std::size_t i) {
        return smoke_run(*items[i].s, items[i].kind, items[i].dt, z.t_run);
    });
    progress.tick(2);
    return out;
}

// ------------------------------------------------------------------ tables

void write_limits(std::FILE* f, const std::vector<Scan>& ss) {
    std::fputs("scene,integrator,criterion,k,m,v_eq,predicted_dt,measured_dt,ratio,stable_side,unstable_side,"
               "grid_points,transitions\n", f);
    for (const Scan& sc : ss)
        for (const auto& [criterion, ts] : {std::pair{"equilibrium", &sc.equilibrium}, {"bounded_from_rest", &sc.rest}}) {
            const double m = sc.first_loss(*ts);
            double above = nan_v;
            for (const Transition& t : *ts)
                if (t.stable_below) { above = t.above; break; }
            std::fprintf(f, "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%zu,%zu\n", sc.smoke->name.c_str(), to_string(sc.kind),
                         criterion, num(sc.smoke->k).c_str(), num(sc.smoke->m).c_str(), num(sc.smoke->v_eq).c_str(),
                         num(sc.predicted).c_str(), num(m).c_str(), num(m / sc.predicted).c_str(), num(m).c_str(),
                         num(above).c_str(), sc.pts.size(), ts->size());
        }
}

void write_transitions(std::FILE* f, const std::vector<Scan>& ss) {
    std::fputs("scene,integrator,criterion,below,above,stable_below,below_over_limit\n", f);
    for (const Scan& sc : ss)
        for (const auto& [criterion, ts] : {std::pair{"equilibrium", &sc.equilibrium}, {"bounded_from_rest", &sc.rest}})
            for (const Transition& t : *ts)
                std::fprintf(f, "%s,%s,%s,%s,%s,%d,%s\n", sc.smoke->name.c_str(), to_string(sc.kind), criterion,
                             num(t.below).c_str(), num(t.above).c_str(), int(t.stable_below),
                             num(t.below / sc.predicted).c_str());
}

// Every grid point of every scan, and for the bifurcation diagram the samples after
// the transient (one row with u = NaN for a run that diverged).
void write_scan(std::FILE* grid, std::FILE* bif, const std::vector<Scan>& ss) {
    std::fputs("scene,integrator,dt,dt_over_unit,decays,bounded,period\n", grid);
    std::fputs("scene,integrator,dt,dt_over_unit,bounded,period,u\n", bif);
    for (const Scan& sc : ss)
        for (const ScanPoint& p : sc.pts) {
            const std::string head = sc.smoke->name + "," + to_string(sc.kind) + "," + num(p.dt) + "," +
                                     num(p.dt / sc.unit);
            std::fprintf(grid, "%s,%d,%d,%d\n", head.c_str(), int(p.decays), int(p.bounded), p.period);
            if (p.u.empty()) std::fprintf(bif, "%s,0,0,nan\n", head.c_str());
            for (double u : p.u) std::fprintf(bif, "%s,%d,%d,%s\n", head.c_str(), int(p.bounded), p.period, num(u).c_str());
        }
}

// |R(z)| on the negative real axis, and each smoke case's z at the book's dt.
void write_stability_function(std::FILE* f, std::FILE* marks, const std::vector<Smoke>& smokes) {
    std::fputs("z,euler_and_book,heun,rk4\n", f);
    for (int i = 0; i <= 700; ++i) {
        const double z = -6.5 + 0.01 * i;
        std::fprintf(f, "%s,%s,%s,%s\n", num(z).c_str(), num(r_euler(z)).c_str(), num(r_heun(z)).c_str(),
                     num(r_rk4(z)).c_str());
    }
    std::fputs("scene,k,m,v_eq,dt,z,euler_and_book,heun,rk4\n", marks);
    for (const Smoke& s : smokes) {
        if (s.name == "smoke_thrown") continue;  // the same equilibrium as smoke_fall
        const double z = -stiff_rate(s) * book_dt;
        std::fprintf(marks, "%s,%s,%s,%s,%s,%s,%s,%s,%s\n", s.name.c_str(), num(s.k).c_str(), num(s.m).c_str(),
                     num(s.v_eq).c_str(), num(book_dt).c_str(), num(z).c_str(), num(r_euler(z)).c_str(),
                     num(r_heun(z)).c_str(), num(r_rk4(z)).c_str());
    }
}

void write_smoke(std::FILE* runs, std::FILE* series, const std::vector<SmokeRun>& rs) {
    std::fputs("scene,integrator,dt,stable,max_speed_ratio,final_speed_error,unstable_t,cause\n", runs);
    std::fputs("scene,integrator,dt,t,speed_over_v_eq\n", series);
    for (const SmokeRun& r : rs) {
        // The simulator's message, quoted (it holds commas).
        std::fprintf(runs, "%s,%s,%s,%d,%s,%s,%s,\"%s\"\n", r.scene.c_str(), r.integrator.c_str(), num(r.dt).c_str(),
                     int(r.stable), num(r.max_speed_ratio).c_str(), num(r.final_error).c_str(),
                     num(r.unstable_t).c_str(), r.cause.c_str());
        for (const auto& [t, v] : r.speed)
            std::fprintf(series, "%s,%s,%s,%s,%s\n", r.scene.c_str(), r.integrator.c_str(), num(r.dt).c_str(),
                         num(t).c_str(), num(v).c_str());
        std::fputs("\n", series);
    }
}

// ------------------------------------------------------------------ figures and findings

void add_limit_figures(StudySummary& s, const std::vector<Scan>& ss) {
    for (IntegratorKind kind : limit_integrators) {
        const std::string n = to_string(kind);
        const Scan* w = find_scan(ss, "smoke_wind", kind);
        const Scan* f = find_scan(ss, "smoke_fall", kind);
        const std::string pred = kind == IntegratorKind::rk4 ? "2.7853 m/(2 k v_eq)" : "m/(k v_eq)";
        s.add("stability_limit_ratio_" + n, w->first_loss(w->equilibrium) / w->predicted, "1",
              "smoke (m = 1 g, r = 5 cm) in the book's 10 m/s wind: largest dt at which a 1e-6 perturbation of the "
              "equilibrium velocity decays (scan over dt, the transition located between grid points), over the "
              "linear prediction " + pred + " (k = ½ρCdA, v_eq the equilibrium speed)");
        s.add("stability_limit_predicted_" + n, w->predicted, "s", "that prediction " + pred + " for the smoke in wind");
        s.add("stability_limit_ratio_" + n + "_fall", f->first_loss(f->equilibrium) / f->predicted, "1",
              "the same for the smoke falling in still air (v_eq = terminal speed)");
        s.add("stability_blowup_ratio_" + n, w->first_loss(w->rest) / w->predicted, "1",
              "smoke in wind from rest: the smallest dt of the scan at which the run leaves the simulator's "
              "instability bounds (located between grid points), over the linear prediction (between 1 and this "
              "the speed swings boundedly around v_eq)");
        s.add("stability_blowup_ratio_" + n + "_fall", f->first_loss(f->rest) / f->predicted, "1",
              "the same in still air (the drag map depends on dt only through dt/dt*)");
    }
    const Scan* b = find_scan(ss, "smoke_wind", IntegratorKind::book);
    int windows = 0;
    double start = nan_v, end = nan_v;
    for (const Transition& t : b->rest) {
        if (!t.stable_below) {
            ++windows;
            if (windows == 1) start = t.above;
        } else if (windows == 1 && std::isnan(end) && !std::isnan(start)) {
            end = t.below;
        }
    }
    s.add("book_bounded_windows", windows, "1",
          "smoke in the book's wind from rest, book scheme: dt intervals above the first divergence in which the run "
          "is bounded again (the scan's grid up to 3 m/(k v_eq))");
    s.add("book_bounded_window_start", start, "s",
          "smoke in the book's wind from rest, book scheme: smallest dt of the first interval above the first "
          "divergence in which the run is bounded again (NaN: none), located to 1e-7 relative");
    s.add("book_bounded_window_end", end, "s", "largest dt of that bounded interval");
    s.add("book_period2_onset", onset_beyond_period(*b, 1), "s",
          "first grid dt at which the book's run from rest settles on no fixed point (period 2 or more): the grid's "
          "resolution above the linear limit");
    s.add("book_period4_onset", onset_beyond_period(*b, 2), "s", "first grid dt beyond period 2");
    s.add("book_period8_onset", onset_beyond_period(*b, 4), "s", "first grid dt beyond period 4");
    s.add("book_scan_step", b->pts[1].dt - b->pts[0].dt, "s", "spacing of the scan's dt grid (smoke in wind)");
    const Scan* r = find_scan(ss, "smoke_relative", IntegratorKind::book);
    s.add("relative_wind_limit_book", r->first_loss(r->equilibrium), "s",
          "smoke in a 10 m/s relative wind (drag on v - w): largest dt at which a perturbation of the equilibrium "
          "decays, book scheme (prediction m/(k vt) = vt/g: the relative speed settles at the terminal speed)");
    s.add("relative_wind_limit_ratio_book", r->first_loss(r->equilibrium) / r->predicted, "1", "over that prediction");
}

// The relative wind at the book's dt: the equilibrium's linear stability, a smoke particle
// released moving with the air (relative speed 0, rising to vt), and one released at rest
// (relative speed |w| = 10 m/s at first, where the step limit is m/(k |w|)).
void add_relative_figures(StudySummary& s, Smoke rel, const Sizes& z) {
    s.add("relative_wind_equilibrium_decays_book_dt_0_1",
          perturbation_decays(rel, IntegratorKind::book, book_dt, z.probe_steps) ? 1.0 : 0.0, "1",
          "1 if a 1e-6 perturbation of the relative-wind equilibrium decays under the book's scheme at dt = 0.1 s");
    const SmokeRun rest = smoke_run(rel, IntegratorKind::book, book_dt, z.t_run);
    s.add("relative_wind_from_rest_unstable_book_dt_0_1", rest.stable ? 0.0 : 1.0, "1",
          "1 if the book's scheme at dt = 0.1 s goes unstable for smoke released at rest into the 10 m/s relative "
          "wind (its first relative speed is 10 m/s, where the limit is m/(k 10 m/s))");
    s.add("relative_wind_from_rest_unstable_t_book_dt_0_1", rest.unstable_t, "s", "when (NaN: stable)");
    rel.scene.particle[0].velocity = {rel.wx, rel.wy};
    const SmokeRun along = smoke_run(rel, IntegratorKind::book, book_dt, z.t_run);
    s.add("relative_wind_with_air_final_error_book_dt_0_1", along.stable ? along.final_error : nan_v, "1",
          "book scheme, dt = 0.1 s, smoke released moving with the air: |v(T) - (w + vt ê)| / vt at the end (NaN: "
          "unstable)");
}

void add_option_figures(StudySummary& s, const std::vector<SmokeRun>& rs) {
    double worst = 0.0, worst_final = 0.0;
    for (const SmokeRun& r : rs) {
        if (r.integrator != "implicit" && r.integrator != "substep") continue;
        worst = std::max(worst, r.max_speed_ratio);
        worst_final = std::max(worst_final, r.stable ? r.final_error : std::numeric_limits<double>::infinity());
    }
    s.add("stable_options_max_speed_ratio", worst, "1",
          "implicit and substep, smoke in the book's wind from rest and smoke thrown at 20 m/s in still air, dt = 0.1 "
          "and 1 s: largest speed over max(|v0|, v_eq) (1 or less: bounded by the physics)");
    s.add("stable_options_final_speed_error", worst_final, "1",
          "the same runs: largest |v(T) - v_eq|/v_eq at the end");
    for (const SmokeRun& r : rs) {
        if (r.integrator != "book") continue;
        const std::string tag = r.scene + "_dt_" + (r.dt < 0.5 ? "0_1" : "1");
        s.add("book_unstable_" + tag, r.stable ? 0.0 : 1.0, "1",
              "1 if the book's scheme went unstable (" + r.scene + ", dt = " + fmt(r.dt) + " s)");
    }
}

std::string range_text(double a, double b) { return fmt(a, 7) + "–" + fmt(b, 7) + " s"; }

void add_findings(StudySummary& s, const std::vector<Smoke>& smokes, const std::vector<Scan>& ss,
                  const std::vector<SmokeRun>& rs) {
    const Smoke& w = smokes[0];
    const Scan* b = find_scan(ss, "smoke_wind", IntegratorKind::book);
    const Scan* r4 = find_scan(ss, "smoke_wind", IntegratorKind::rk4);
    const Scan* h = find_scan(ss, "smoke_wind", IntegratorKind::heun);
    const double z = -stiff_rate(w) * book_dt;
    s.findings.push_back(
        "Smoke (m = 1 g, r = 5 cm) in the book's 10 m/s wind, which the book applies as a constant force: with "
        "k = ½ρCdA = " + fmt(w.k, 3) + " kg/m the drag constant and v_eq = " + fmt(w.v_eq, 4) +
        " m/s the speed at which drag k v_eq² balances weight and wind, the equilibrium is linearly stable for the "
        "book's scheme and explicit Euler while dt < m/(k v_eq) = " + fmt(b->predicted, 4) +
        " s; a scan of " + std::to_string(b->pts.size()) + " dt from 0.5 to 3 times that measures " +
        fmt(b->first_loss(b->equilibrium), 7) + " s (ratio " + fixed(b->first_loss(b->equilibrium) / b->predicted, 4) +
        "), Heun " + fmt(h->first_loss(h->equilibrium), 4) + " s, RK4 " + fmt(r4->first_loss(r4->equilibrium), 4) +
        " s (predicted 1.3926 m/(k v_eq) = " + fmt(r4->predicted, 4) + " s).");
    s.findings.push_back(
        "Above that limit the book's scheme does not explode at once: from rest its speed swings boundedly around "
        "v_eq, period 2 from dt ≈ " + fmt(s.value("book_period2_onset"), 4) + " s, period 4 from ≈ " +
        fmt(s.value("book_period4_onset"), 4) + " s, period 8 from ≈ " + fmt(s.value("book_period8_onset"), 4) +
        " s (grid step " + fmt(s.value("book_scan_step"), 2) + " s), then irregularly (the bifurcation diagram); a run "
        "from rest first leaves the bounds at " + fmt(b->first_loss(b->rest), 7) + " s (" +
        fixed(b->first_loss(b->rest) / b->predicted, 4) + " m/(k v_eq))" +
        (s.value("book_bounded_windows") > 0
             ? ", is bounded again for " + range_text(s.value("book_bounded_window_start"), s.value("book_bounded_window_end"))
             : std::string()) +
        " and diverges at every larger scanned dt. The map u' = u + (dt/dt*)(1 - u|u|) depends on dt only through "
        "dt/dt*: in still air (dt* = vt/g) the run from rest first diverges at " +
        fixed(s.value("stability_blowup_ratio_book_fall"), 4) + " dt* as well.");
    s.findings.push_back(
        "At the book's dt = 0.1 s the smoke's z = -2 k v_eq dt/m = " + fixed(z, 2) + " lies far outside every "
        "explicit scheme's real-axis stability interval (z >= -2; RK4 z >= -2.785): |R(z)| = " + fixed(r_euler(z), 2) +
        " for explicit and the book's semi-implicit Euler (the same velocity update), " + fixed(r_heun(z), 1) +
        " for Heun, " + fixed(r_rk4(z), 1) + " for RK4.");
    const Smoke& rel = smokes[3];
    const double rel_limit = s.value("relative_wind_limit_book");
    const bool decays = s.value("relative_wind_equilibrium_decays_book_dt_0_1") > 0.5;
    s.findings.push_back(
        "The " + fmt(b->predicted, 3) + " s limit belongs to the book's constant-force wind, which pushes the smoke "
        "through still air at v_eq = " + fmt(w.v_eq, 3) + " m/s. With the relative wind (drag on v - w) the smoke "
        "drifts with the air and its relative speed settles at the terminal speed vt = " + fmt(rel.v_eq, 3) +
        " m/s: the limit is m/(k vt) = vt/g = " + fmt(predicted_limit(rel, IntegratorKind::book), 3) +
        " s (measured " + fmt(rel_limit, 4) + " s), and at dt = 0.1 s the equilibrium is " +
        (decays ? "stable" : "NOT stable") + " under the book's scheme (a 1e-6 perturbation " +
        (decays ? "decays" : "does not decay") + "; released moving with the air, the smoke ends " +
        fmt(s.value("relative_wind_with_air_final_error_book_dt_0_1"), 2) + " vt from the equilibrium velocity (" +
        fmt(rel.eq_vx, 3) + ", " + fmt(rel.eq_vy, 3) + ") m/s). Released at rest it first meets the air at 10 m/s, "
        "where the limit is again 0.0345 s: at dt = 0.1 s that run " +
        (s.value("relative_wind_from_rest_unstable_book_dt_0_1") > 0.5
             ? "diverges at t = " + fmt(s.value("relative_wind_from_rest_unstable_t_book_dt_0_1"), 3) + " s"
             : std::string("stays bounded")) +
        " (the step limit follows the largest relative speed, not only the equilibrium's).");
    double worst = 0.0;
    std::string book_blowup;
    for (const SmokeRun& r : rs) {
        if (r.integrator == "implicit" || r.integrator == "substep") worst = std::max(worst, r.max_speed_ratio);
        if (r.integrator == "book" && r.scene == "smoke_wind" && r.dt < 0.5 && !r.stable)
            book_blowup = " while the book's scheme at dt = 0.1 s in the book's wind diverges at t = " + fmt(r.unstable_t) +
                          " s";
    }
    s.findings.push_back("Implicit drag and drag-limited substeps stay bounded at dt = 0.1 s and 1 s on both smoke scenes "
                         "(largest speed " + fixed(worst, 4) + " x the physical bound)" + book_blowup + ".");
}

void plot_all(const StudyContext& ctx, StudySummary& s, const std::vector<Smoke>& smokes, const std::vector<Scan>& ss) {
    const std::string dir = ctx.out_dir + "/";
    auto csv = [&](const char* name) { return gp_string(dir + name); };
    const Scan* b = find_scan(ss, "smoke_wind", IntegratorKind::book);
    study_files::plot(ctx, s, "stability-bifurcation.gp", "stability-bifurcation",
                      {{"data", csv("stability-bifurcation.csv")},
                       {"limit", num(b->predicted)},
                       {"diverges", num(b->first_loss(b->rest))},
                       {"win_lo", num(s.value("book_bounded_window_start"))},
                       {"win_hi", num(s.value("book_bounded_window_end"))},
                       {"v_eq", num(smokes[0].v_eq)},
                       {"k", num(smokes[0].k)}});
    study_files::plot(ctx, s, "stability-function.gp", "stability-function",
                      {{"data", csv("stability-function.csv")}, {"marks", csv("stability-function-marks.csv")}});
    study_files::plot(ctx, s, "stability-limit.gp", "stability-limit", {{"data", csv("stability-limits.csv")}});
    for (const char* scene : {"smoke_wind", "smoke_thrown"})
        study_files::plot(ctx, s, "stability-smoke.gp", std::string("stability-") + scene,
                          {{"data", csv("stability-smoke-series.csv")}, {"scene", gp_string(scene)}});
}

}  // namespace

Sizes sizes_for(bool quick) {
    Sizes z;
    // Full: a finer grid for the diagram and longer probes (about 60 million one-particle
    // steps over the nine scans); quick: about 9 million.
    z.scan_points = quick ? 241 : 601;
    z.probe_steps = quick ? 2000 : 8000;
    z.from_rest_steps = quick ? 2000 : 4000;
    z.attractor_samples = 64;
    z.t_run = quick ? 10.0 : 30.0;
    return z;
}

long long ticks() { return 2 * long(limit_integrators.size()) + 1 + 2; }

struct Measured {
    std::vector<Smoke> smokes;
    std::vector<Scan> scans;
    std::vector<SmokeRun> runs;
};

std::shared_ptr<const Measured> measure(const Sizes& z, Sweep& sweep, Progress& progress) {
    auto m = std::make_shared<Measured>();
    m->smokes = {make_smoke("smoke_wind", Wind::book, {0.0, 0.0}), make_smoke("smoke_fall", Wind::none, {0.0, 0.0}),
                 make_smoke("smoke_thrown", Wind::none, {20.0, 0.0}),
                 make_smoke("smoke_relative", Wind::relative, {0.0, 0.0})};
    const std::vector<Smoke>& smokes = m->smokes;
    std::vector<std::pair<const Smoke*, IntegratorKind>> items;
    for (const Smoke* sm : {&smokes[0], &smokes[1]})
        for (IntegratorKind kind : limit_integrators) items.emplace_back(sm, kind);
    items.emplace_back(&smokes[3], IntegratorKind::book);
    m->scans = sweep.map<Scan>(items.size(), [&](std::size_t i) {
        Scan sc = scan(*items[i].first, items[i].second, z);
        progress.tick();
        return sc;
    });
    for (std::size_t i = 0; i < items.size(); ++i) m->scans[i].smoke = items[i].first;
    m->runs = stable_option_runs(smokes, z, sweep, progress);
    return m;
}

double write(const StudyContext& ctx, StudySummary& s, const Sizes& z, const Measured& m) {
    const std::vector<Smoke>& smokes = m.smokes;
    const std::vector<Scan>& scans = m.scans;
    const std::vector<SmokeRun>& runs = m.runs;
    {
        using study_files::open_table;
        write_limits(open_table(ctx, s, "stability-limits.csv").get(), scans);
        write_transitions(open_table(ctx, s, "stability-transitions.csv").get(), scans);
        write_scan(open_table(ctx, s, "stability-scan.csv").get(), open_table(ctx, s, "stability-bifurcation.csv").get(),
                   scans);
        write_stability_function(open_table(ctx, s, "stability-function.csv").get(),
                                 open_table(ctx, s, "stability-function-marks.csv").get(), smokes);
        write_smoke(open_table(ctx, s, "stability-smoke.csv").get(),
                    open_table(ctx, s, "stability-smoke-series.csv").get(), runs);
    }
    add_limit_figures(s, scans);
    add_relative_figures(s, smokes[3], z);
    s.add("rk4_real_axis_stability_bound", rk4_real_axis_bound(), "1",
          "|z| where RK4's stability polynomial returns to 1 on the negative real axis");
    s.add("smoke_z_at_book_dt", -stiff_rate(smokes[0]) * book_dt, "1",
          "z = -2 k v_eq dt/m of the smoke in the book's wind at dt = 0.1 s");
    add_option_figures(s, runs);
    add_findings(s, smokes, scans, runs);
    s.extra["stability_limit_derivation"] =
        "drag F = -k|q|q on the velocity q relative to the air, k = ½ρCdA; Jacobian eigenvalues -2k|q|/m (along q) "
        "and -k|q|/m (across); at the equilibrium speed v_eq (k v_eq² = |constant forces|): lambda = -2 k v_eq/m. "
        "Euler, the book's semi-implicit Euler (the same velocity update) and Heun are stable on the real axis for "
        "dt|lambda| <= 2: dt* = m/(k v_eq); RK4 for dt|lambda| <= 2.7853: dt* = 1.3926 m/(k v_eq)";
    s.extra["stability_scan"] = "every criterion on a grid of " + std::to_string(z.scan_points) +
                                " dt from 0.5 to 3 m/(k v_eq); each change between neighbouring grid points located "
                                "by bisection to a relative width of 1e-7";
    for (const SmokeRun& r : runs)
        if (r.integrator == "book" && !r.stable)
            s.extra["book_smoke_instability_" + r.scene + "_dt_" + fmt(r.dt)] = "t = " + fmt(r.unstable_t) + " s: " + r.cause;
    plot_all(ctx, s, smokes, scans);
    return predicted_limit(smokes[0], IntegratorKind::book);
}

}  // namespace eulerlab::stability_smoke
