// Study 1: stability and convergence (DESIGN.md §4).
//
// Three one-particle scenes (m = 1 kg, r = 0.1 m, double unless stated), each integrated
// by every integrator at dt = 0.1/k (so that every dt divides the 0.1 s sample spacing)
// and by the reference solver (CVODE Adams at rtol = atol = 1e-12) at the same samples:
//   drag    fall from rest at the book's spawn height, gravity + still-air drag (no ground);
//   free    the same without drag (gravity only);
//   impact  a 10 m drop onto the ground y = 100 m, e = 0.6, no drag, a few bounces: the
//           book keeps its one-step impact force, every other integrator the impulse.
// The adaptive integrator is swept over its tolerance at the outer dt = 0.1 s instead.
//
// Errors: max, RMS and final position error against the reference (compare_trajectories).
// The reference's own error estimate (the same run at 100x tighter tolerance) is stated
// with every comparison; an error below 10x the estimate is not reported (NaN in the CSV,
// the bound beside it) and never enters a fit. The reference itself is checked against
// the closed forms of all three scenes (reference/closed_forms.h).
//
// Yardstick: where a closed form exists for the whole run (the drag fall and the free
// fall) the errors of the fits are taken against it, so that they are limited by the
// simulator's own rounding only, not by the reference's tolerance; elsewhere against the
// reference.
//
// Observed order, the asymptotic-range rule (stated in the summary too):
//   1. candidates: stable runs whose max error is resolved. Against a closed form:
//      >= 100x the random-walk round-off estimate u sqrt(N) (Y + V T) (u the unit
//      round-off, N the steps, Y the largest |coordinate|, V the largest speed, T the
//      duration: one rounding of the position and one of the velocity per step, of
//      random sign; it lies above RK4's measured plateau on the drag fall). Against the
//      reference: >= 10x its error estimate and >= the worst-case round-off bound
//      u N (Y + V T) (every rounding in one direction);
//   2. local slopes d log(err) / d log(dt) between neighbouring candidates, from the
//      smallest dt up;
//   3. the range starts at the first pair of successive local slopes that agree within
//      0.1, and grows towards larger dt while each next local slope stays within 0.1 of
//      the mean of the slopes already in the range;
//   4. the order is the least-squares slope of log(err) on log(dt) over the range (at
//      least 3 points), with its standard uncertainty sqrt(SSR/(n-2)/Sxx).
//
// Float floor: the book and symplectic schemes in float on the drag fall, dt down to
// 1e-5 s (1e-6 s at full size): the smallest max error reached and the dt where it is
// reached (below it float rounding grows faster than the truncation error shrinks).
//
// Stiff drag (smoke) is studies/stability_smoke.cpp: scans over dt, the bifurcation diagram,
// the stability functions, the relative wind and the stable options.
#include "studies/stability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "reference/closed_forms.h"
#include "reference/compare.h"
#include "reference/reference.h"
#include "sim/drag_scale.h"
#include "sim/forces.h"
#include "sim/plan.h"
#include "sim/run.h"
#include "sim/stability.h"
#include "sim/step.h"
#include "sim/world.h"
#include "studies/archive_types.h"
#include "studies/drag_fall_error.h"
#include "studies/fit.h"
#include "studies/progress.h"
#include "studies/sim_runs.h"
#include "studies/stability_smoke.h"
#include "studies/study_files.h"
#include "studies/sweep.h"
#include "studies/text_format.h"

namespace eulerlab {

namespace {

using study_files::num;
using text::fixed;
using text::fmt;
using text::plus_minus;

constexpr double sample_dt = 0.1;      // s: every dt of the sweep divides it
constexpr double closed_sample_dt = 0.2;  // s: the same for the scenes with a closed form (see Sizes)
constexpr double g_abs = 9.8;          // m/s²
constexpr double x_start = 512.0;      // m
constexpr double y_start = 743.0;      // m: the middle of the book code's spawn band
constexpr double ground_y = 100.0;     // m
constexpr double drop = 10.0;          // m above the contact line (impact scene)
constexpr double impact_e = 0.6;
constexpr double reference_rtol = 1e-12;
constexpr double resolution_factor = 10.0;  // errors below 10x the reference estimate are not reported
constexpr double roundoff_factor = 100.0;   // closed-form yardstick: errors below 100x the round-off estimate
constexpr double slope_agreement = 0.1;
const double nan_v = std::numeric_limits<double>::quiet_NaN();

const std::vector<IntegratorKind> all_integrators = {
    IntegratorKind::book, IntegratorKind::euler,    IntegratorKind::symplectic, IntegratorKind::heun,
    IntegratorKind::rk4,  IntegratorKind::adaptive, IntegratorKind::implicit,   IntegratorKind::substep};

struct Sizes {
    std::vector<int> ks;           // dt = 0.1/k, every integrator but adaptive
    std::vector<int> closed_ks;    // dt = 0.2/k on the scenes with a closed form
    std::vector<int> float_ks;     // float sweep
    std::vector<double> tolerances;  // adaptive, m/s per step
    double t_drag, t_free, t_impact;  // s
};

// The scenes with a closed form (drag and free fall) are sampled every 0.2 s and swept at
// dt = 0.2/k with every k from 1 to 16: RK4's error on the drag fall falls below 100x the
// round-off estimate near dt = 0.012 s, so its asymptotic range lies above that, and only
// a dense grid of large steps resolves it.


Sizes sizes_for(bool quick) {
    Sizes z;
    if (quick) {
        z.ks = {1, 2, 4, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000};
        z.closed_ks = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 20, 25, 40, 50, 100, 200, 400, 500, 1000, 2000};
        z.float_ks = {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000};
        z.tolerances = {1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6};
        z.t_drag = 10.0;
        z.t_free = 10.0;
        z.t_impact = 4.5;
    } else {
        z.ks = {1, 2, 4, 5, 8, 10, 16, 20, 25, 40, 50, 80, 100, 125, 200, 250, 400, 500, 1000, 2000, 5000, 10000};
        z.closed_ks = {1,   2,   3,   4,   5,    6,    7,    8,    9,    10,   11,    12,    13,    14,   15, 16,
                       20,  25,  32,  40,  50,   80,   100,  125,  160,  200,  250,   400,   500,   800,  1000,
                       2000, 4000, 5000, 10000, 20000};
        z.float_ks = {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000, 20000, 50000, 100000};
        z.tolerances = {1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8};
        z.t_drag = 30.0;
        z.t_free = 30.0;
        z.t_impact = 4.5;
    }
    return z;
}

// ------------------------------------------------------------------------ scenes

Scene one_particle(double m, double r, Vec2d position, Vec2d velocity) {
    Scene s = bare_scene("stability study");
    add_particle(s, position, velocity, m, r);
    s.gravity = GravityDef{{0.0, -g_abs}};
    return s;
}

struct Case {
    std::string name;
    Scene scene;
    double t_end;
    double spacing = sample_dt;  // s: between samples
};

Case drag_case(double t_end) {
    Case c{"drag", one_particle(1.0, 0.1, {x_start, y_start}, {0.0, 0.0}), t_end, closed_sample_dt};
    c.scene.drag = DragDef{};
    return c;
}

Case free_case(double t_end) {
    return {"free", one_particle(1.0, 0.1, {x_start, y_start}, {0.0, 0.0}), t_end, closed_sample_dt};
}

std::string mode_suffix(CollisionMode m) {
    return m == CollisionMode::discrete ? "" : std::string("_") + to_string(m);
}

Case impact_case(double t_end, CollisionMode mode = CollisionMode::discrete) {
    Case c{"impact" + mode_suffix(mode), one_particle(1.0, 0.1, {x_start, ground_y + 0.1 + drop}, {0.0, 0.0}), t_end};
    c.scene.ground = GroundDef{ground_y, impact_e};
    c.scene.run.collisions = mode;
    return c;
}

// The same drop with still-air drag and a sideways 2 m/s: no closed form, and smooth
// between impacts (drag -k|v|v has a discontinuous second derivative at v = 0, which a
// purely vertical bounce crosses at each apex and which costs RK4 an order there).
Case drag_bounce_case(double t_end, CollisionMode mode) {
    Case c{"drag_bounce" + mode_suffix(mode), one_particle(1.0, 0.1, {x_start, ground_y + 0.1 + drop}, {2.0, 0.0}),
           t_end};
    c.scene.ground = GroundDef{ground_y, impact_e};
    c.scene.drag = DragDef{};
    c.scene.run.collisions = mode;
    return c;
}

bool is_impact(const std::string& name) { return name.rfind("impact", 0) == 0; }
bool is_bounce(const std::string& name) { return is_impact(name) || name.rfind("drag_bounce", 0) == 0; }

// Closed form of each scene's reference trajectory at time t (DESIGN.md §2).
Vec2d closed_form_position(const Case& c, const Plan<double>& plan, double t) {
    const double x0 = plan.initial.x[0], y0 = plan.initial.y[0];
    if (c.name == "drag") {
        const double k = drag_constant(plan.drag->half_rho, plan.props.area[0], plan.drag->cd);
        const double vt = closed_form::terminal_speed(plan.props.mass[0], g_abs, k);
        return {x0, closed_form::drag_fall_position(y0, vt, g_abs, t)};
    }
    if (c.name == "free") return {x0, closed_form::free_fall_position(y0, 0.0, -g_abs, t)};
    if (!is_impact(c.name)) return {nan_v, nan_v};  // drag bounce: no closed form
    const double line = ground_y + plan.props.radius[0];
    return {x0, line + closed_form::bounce_height(y0 - line, g_abs, impact_e, t)};
}

double closed_form_error(const Case& c, const Plan<double>& plan, const Trajectory& tr) {
    double e = 0.0;
    for (std::size_t k = 0; k < tr.t.size(); ++k) {
        const Vec2d p = closed_form_position(c, plan, tr.t[k]);
        e = std::max(e, std::hypot(tr.samples[k].x[0] - p.x, tr.samples[k].y[0] - p.y));
    }
    return e;
}

// ------------------------------------------------------------------------ reference

struct ReferenceRun {
    Trajectory traj;
    double estimate = nan_v;           // m: max position error against the 100x tighter run
    double estimate_velocity = nan_v;  // m/s
    double closed_form = nan_v;        // m: max position error against the closed form
    double y_scale = 0.0;              // m: largest |coordinate|
    double v_scale = 0.0;              // m/s: largest speed
    ReferenceStats stats;
};

template <class A>
void fields(A& a, ReferenceRun& r) { a(r.traj, r.estimate, r.estimate_velocity, r.closed_form, r.y_scale, r.v_scale, r.stats); }

ReferenceRun reference_for(const Case& c) {
    Scene s = c.scene;
    s.run.t_end = c.t_end;
    const Plan<double> plan = compile_plan<double>(s);
    const std::vector<double> times = uniform_sample_times(c.t_end, c.spacing);
    ReferenceOptions o;
    o.rtol = reference_rtol;
    o.atol = 1e-12;
    ReferenceResult r = integrate_reference(plan, times, o);
    const ReferenceErrorEstimate est = reference_error_estimate(plan, times, o, r);
    ReferenceRun out;
    out.estimate = est.max_position_error;
    out.estimate_velocity = est.max_velocity_error;
    out.closed_form = closed_form_error(c, plan, r.trajectory);
    for (const State<double>& st : r.trajectory.samples) {
        out.y_scale = std::max({out.y_scale, std::fabs(st.x[0]), std::fabs(st.y[0])});
        out.v_scale = std::max(out.v_scale, std::hypot(st.vx[0], st.vy[0]));
    }
    out.stats = r.stats;
    out.traj = std::move(r.trajectory);
    return out;
}

// ------------------------------------------------------------------------ simulator runs

using sim_runs::Sampled;
using sim_runs::sampled_run;

struct Point {
    std::string scene;
    IntegratorKind kind;
    ScalarKind scalar;
    double dt = nan_v;          // s: outer step
    double tolerance = nan_v;   // adaptive only
    double h = nan_v;           // s: the step of the x axis (dt; adaptive: t_end/attempts)
    long long steps = 0, substeps = 0;
    bool stable = true;
    TrajectoryError err;
    double closed_form = nan_v;  // m: max position error against the closed form
    double floor = nan_v;        // m: 10x the reference estimate
    double roundoff = nan_v;     // m: the round-off bound u N (Y + V T)
    bool resolved = false, above_roundoff = false, in_fit = false;
    // The error the fits use: against the closed form where the scene has one, else the
    // reference; its resolution floor, and whether it is above it.
    bool closed_yard = false;
    double yard_error = nan_v, yard_floor = nan_v;
    bool yard_ok = false;
};

template <class A>
void fields(A& a, Point& p) {
    a(p.scene, p.kind, p.scalar, p.dt, p.tolerance, p.h, p.steps, p.substeps, p.stable, p.err, p.closed_form, p.floor,
      p.roundoff, p.resolved, p.above_roundoff, p.in_fit, p.closed_yard, p.yard_error, p.yard_floor, p.yard_ok);
}

bool has_closed_yardstick(const std::string& scene) { return scene == "drag" || scene == "free"; }

double unit_roundoff(ScalarKind s) {
    return stored_as_float(s) ? 0.5 * std::numeric_limits<float>::epsilon()
                                : 0.5 * std::numeric_limits<double>::epsilon();
}

template <class T>
Point run_point(const Case& c, const ReferenceRun& ref, IntegratorKind kind, double dt, double tol, long long every) {
    Scene s = c.scene;
    s.run.integrator = kind;
    s.run.dt = dt;
    s.run.t_end = c.t_end;
    s.run.scalar = std::is_same_v<T, float> ? ScalarKind::f32 : ScalarKind::f64;
    if (!std::isnan(tol)) s.run.adaptive_tolerance = tol;
    const Plan<T> plan = compile_plan<T>(s);
    const Sampled r = sampled_run(plan, every);
    Point p;
    p.scene = c.name;
    p.kind = kind;
    p.scalar = s.run.scalar;
    p.dt = dt;
    p.tolerance = tol;
    p.steps = r.steps;
    p.substeps = r.substeps;
    // Adaptive: each attempt is one step of h and two of h/2 (3 substeps); rejected
    // attempts count, so h is the mean time advanced per attempt.
    p.h = kind == IntegratorKind::adaptive && r.substeps > 0 ? c.t_end / (double(r.substeps) / 3.0) : dt;
    p.floor = resolution_factor * ref.estimate;
    p.stable = !r.bad && r.traj.t.size() == ref.traj.t.size();
    if (!p.stable) return p;
    p.err = compare_trajectories(r.traj, ref.traj, plan.world);
    const Plan<double> dplan = compile_plan<double>(s);
    p.closed_form = closed_form_error(c, dplan, r.traj);
    const double n = double(r.substeps > 0 ? r.substeps : r.steps);
    p.roundoff = unit_roundoff(p.scalar) * n * (ref.y_scale + ref.v_scale * c.t_end);
    p.resolved = p.err.max_position_error >= p.floor;
    p.above_roundoff = p.err.max_position_error >= p.roundoff;
    p.closed_yard = has_closed_yardstick(c.name);
    if (p.closed_yard) {
        p.yard_error = p.closed_form;
        p.yard_floor = roundoff_factor * unit_roundoff(p.scalar) * std::sqrt(n) * (ref.y_scale + ref.v_scale * c.t_end);
        p.yard_ok = p.yard_error >= p.yard_floor;
    } else {
        p.yard_error = p.err.max_position_error;
        p.yard_floor = std::max(p.floor, p.roundoff);
        p.yard_ok = p.resolved && p.above_roundoff;
    }
    return p;
}

// ------------------------------------------------------------------------ fits

struct OrderFit {
    std::string scene, integrator, scalar, axis;  // axis: "dt", "tolerance" or "all" (every resolved point)
    std::string yardstick = "reference";          // or "closed_form"
    fit::Line line;                               // log(err) = log C + p log(x)
    double c() const { return std::exp(line.intercept); }
    double se_c() const { return c() * line.se_intercept; }
    int points = 0;
    double x_min = nan_v, x_max = nan_v;
    std::string note;
};

// The asymptotic-range rule of the file comment, over one series; x(p) is the step (or
// the tolerance). Marks the points it fits.
OrderFit asymptotic_fit(std::vector<Point*> series, const std::function<double(const Point&)>& x, bool mark = true) {
    OrderFit f;
    std::vector<Point*> all;
    for (Point* p : series)
        if (p->stable && p->yard_ok) all.push_back(p);
    std::stable_sort(all.begin(), all.end(), [&](const Point* a, const Point* b) { return x(*a) < x(*b); });
    // Points at the same x (adaptive tolerances loose enough that the step is capped at
    // dt) are one measurement: keep the first.
    std::vector<Point*> c;
    for (Point* p : all)
        if (c.empty() || x(*p) > x(*c.back()) * (1.0 + 1e-9)) c.push_back(p);
    if (c.size() < 3) {
        f.note = "fewer than 3 points resolved and above the round-off floor";
        return f;
    }
    std::vector<double> lx, ly, s;
    for (const Point* p : c) {
        lx.push_back(std::log(x(*p)));
        ly.push_back(std::log(p->yard_error));
    }
    for (std::size_t i = 0; i + 1 < c.size(); ++i) s.push_back((ly[i + 1] - ly[i]) / (lx[i + 1] - lx[i]));
    std::size_t first = 0;
    while (first + 1 < s.size() && std::fabs(s[first] - s[first + 1]) > slope_agreement) ++first;
    if (first + 1 >= s.size()) {
        f.note = "no two successive local slopes agree within 0.1";
        return f;
    }
    std::size_t last = first + 1;  // last local slope in the range
    double sum = s[first] + s[first + 1];
    while (last + 1 < s.size() && std::fabs(s[last + 1] - sum / double(last - first + 1)) <= slope_agreement)
        sum += s[++last];
    std::vector<double> fx(lx.begin() + long(first), lx.begin() + long(last) + 2);
    std::vector<double> fy(ly.begin() + long(first), ly.begin() + long(last) + 2);
    f.line = fit::line(fx, fy);
    f.points = int(fx.size());
    f.yardstick = c.front()->closed_yard ? "closed_form" : "reference";
    f.x_min = std::exp(fx.front());
    f.x_max = std::exp(fx.back());
    if (mark)
        for (std::size_t i = first; i <= last + 1; ++i) c[i]->in_fit = true;
    return f;
}

// Least-squares slope over every resolved point (for the impact scene, whose error is
// set by where the contact falls within a step and has no clean asymptotic range).
OrderFit plain_fit(const std::vector<Point*>& series) {
    OrderFit f;
    std::vector<double> lx, ly;
    for (const Point* p : series)
        if (p->stable && p->resolved) {
            lx.push_back(std::log(p->h));
            ly.push_back(std::log(p->err.max_position_error));
        }
    f.points = int(lx.size());
    if (f.points < 3) return f;
    if (*std::max_element(lx.begin(), lx.end()) - *std::min_element(lx.begin(), lx.end()) < 1e-9) {
        f.note = "every point has the same step";
        return f;
    }
    f.line = fit::line(lx, ly);
    f.x_min = std::exp(*std::min_element(lx.begin(), lx.end()));
    f.x_max = std::exp(*std::max_element(lx.begin(), lx.end()));
    return f;
}

std::vector<Point*> series_of(std::vector<Point>& pts, const std::string& scene, IntegratorKind k, ScalarKind s) {
    std::vector<Point*> out;
    for (Point& p : pts)
        if (p.scene == scene && p.kind == k && p.scalar == s) out.push_back(&p);
    return out;
}

// ------------------------------------------------------------------------ sweeps

std::vector<Point> convergence_sweep(const std::vector<Case>& cases, const std::vector<ReferenceRun>& refs,
                                     const Sizes& z, Sweep& sweep, Progress& progress) {
    std::vector<std::pair<std::size_t, IntegratorKind>> items;
    for (std::size_t i = 0; i < cases.size(); ++i)
        for (IntegratorKind kind : all_integrators) items.emplace_back(i, kind);
    return flatten(sweep.map<std::vector<Point>>(items.size(), [&](std::size_t j) {
        const auto [i, kind] = items[j];
        std::vector<Point> pts;
        // Swept and split contacts take the impulse; the book's scheme is its force.
        if (kind == IntegratorKind::book && cases[i].scene.run.collisions != CollisionMode::discrete) {
            progress.tick();
            return pts;
        }
        if (kind == IntegratorKind::adaptive) {
            const long long every = std::llround(cases[i].spacing / sample_dt);
            for (double tol : z.tolerances)
                pts.push_back(run_point<double>(cases[i], refs[i], kind, sample_dt, tol, every));
        } else {
            const bool closed = has_closed_yardstick(cases[i].name);
            for (int k : closed ? z.closed_ks : z.ks)
                pts.push_back(run_point<double>(cases[i], refs[i], kind, cases[i].spacing / k, nan_v, k));
        }
        progress.tick();
        return pts;
    }));
}

std::vector<Point> float_sweep(const Case& drag, const ReferenceRun& ref, const Sizes& z, Sweep& sweep,
                               Progress& progress) {
    const std::vector<IntegratorKind> kinds{IntegratorKind::book, IntegratorKind::symplectic};
    return flatten(sweep.map<std::vector<Point>>(kinds.size(), [&](std::size_t j) {
        std::vector<Point> pts;
        for (int k : z.float_ks)
            pts.push_back(run_point<float>(drag, ref, kinds[j], sample_dt / k, nan_v,
                                           std::llround(drag.spacing * k / sample_dt)));
        progress.tick();
        return pts;
    }));
}

// ------------------------------------------------------------------------ tables

void write_errors(std::FILE* f, const std::vector<Point>& pts) {
    std::fputs("scene,integrator,scalar,dt,tolerance,h,steps,substeps,stable,max_error,rms_error,final_error,bound,"
               "closed_form_max_error,reference_floor,roundoff_bound,resolved,above_roundoff,in_fit,yardstick,"
               "yard_error,yard_floor,yard_ok\n", f);
    // An error below the floor is refused: NaN, with the floor as its upper bound.
    auto shown = [](const Point& p, double e) { return p.stable && e >= p.floor ? e : nan_v; };
    for (const Point& p : pts) {
        const bool refused = p.stable && !p.resolved;
        std::fprintf(f, "%s,%s,%s,%s,%s,%s,%lld,%lld,%d,%s,%s,%s,%s,%s,%s,%s,%d,%d,%d,%s,%s,%s,%d\n", p.scene.c_str(),
                     to_string(p.kind), to_string(p.scalar), num(p.dt).c_str(), num(p.tolerance).c_str(),
                     num(p.h).c_str(), p.steps, p.substeps, int(p.stable),
                     num(shown(p, p.err.max_position_error)).c_str(), num(shown(p, p.err.rms_position_error)).c_str(),
                     num(shown(p, p.err.final_position_error)).c_str(), num(refused ? p.floor : nan_v).c_str(),
                     num(p.closed_form).c_str(), num(p.floor).c_str(), num(p.roundoff).c_str(), int(p.resolved),
                     int(p.above_roundoff), int(p.in_fit), p.closed_yard ? "closed_form" : "reference",
                     num(p.yard_error).c_str(), num(p.yard_floor).c_str(), int(p.stable && p.yard_ok));
    }
}

void write_fits(std::FILE* f, const std::vector<OrderFit>& fits) {
    std::fputs("scene,integrator,scalar,axis,yardstick,order,uncertainty,intercept,intercept_uncertainty,points,x_min,"
               "x_max,note\n", f);
    for (const OrderFit& o : fits)
        std::fprintf(f, "%s,%s,%s,%s,%s,%s,%s,%s,%s,%d,%s,%s,%s\n", o.scene.c_str(), o.integrator.c_str(),
                     o.scalar.c_str(), o.axis.c_str(), o.yardstick.c_str(), num(o.line.slope).c_str(),
                     num(o.line.se_slope).c_str(), num(o.line.intercept).c_str(), num(o.line.se_intercept).c_str(),
                     o.points, num(o.x_min).c_str(), num(o.x_max).c_str(), o.note.c_str());
}

// Slopes between neighbouring resolved points of each double series (its x the geometric
// mean of the two steps), one block per series for gnuplot.
void write_local_slopes(std::FILE* f, std::vector<Point>& pts, const std::vector<std::string>& scenes) {
    std::fputs("scene,integrator,scalar,h,slope,in_fit\n", f);
    for (const std::string& scene : scenes)
        for (IntegratorKind kind : all_integrators) {
            std::vector<Point*> ser;
            for (Point& p : pts)
                if (p.scene == scene && p.kind == kind && p.scalar == ScalarKind::f64 && p.stable && p.yard_ok)
                    ser.push_back(&p);
            std::stable_sort(ser.begin(), ser.end(), [](const Point* a, const Point* b) { return a->h < b->h; });
            std::vector<double> h, e;
            std::vector<int> fitted;
            for (const Point* p : ser)
                if (h.empty() || p->h > h.back() * (1.0 + 1e-9)) {
                    h.push_back(p->h);
                    e.push_back(p->yard_error);
                    fitted.push_back(int(p->in_fit));
                }
            if (h.size() < 2) continue;
            const std::vector<double> sl = fit::local_slopes(h, e);
            for (std::size_t i = 0; i < sl.size(); ++i)
                std::fprintf(f, "%s,%s,double,%s,%s,%d\n", scene.c_str(), to_string(kind),
                             num(std::sqrt(h[i] * h[i + 1])).c_str(), num(sl[i]).c_str(), fitted[i] && fitted[i + 1]);
            std::fputs("\n", f);
        }
}

std::string collisions_of(const std::string& scene) {
    if (!is_bounce(scene)) return "none";
    if (scene.find("_swept") != std::string::npos) return "swept";
    if (scene.find("_split") != std::string::npos) return "split";
    return "discrete";
}

// The error constant C of err = C dt^p per fit, and the dt each tolerance needs,
// (tol / C)^(1/p): the table a developer reads a step size from.
void write_error_constants(std::FILE* f, const std::vector<OrderFit>& fits, const std::vector<Case>& cases) {
    std::fputs("scene,collisions,integrator,axis,yardstick,t_end,order,order_uncertainty,C,C_uncertainty,C_unit,points,"
               "dt_min,dt_max,dt_for_1m,dt_for_1cm,dt_for_1mm,outside_fitted_range\n", f);
    for (const OrderFit& o : fits) {
        if (o.scalar != "double" || o.axis == "tolerance" || std::isnan(o.line.slope)) continue;
        if (o.integrator == "adaptive") continue;  // its x axis is not the dt a developer sets
        // Discrete and swept bounces move in plateaus (the contact's place in the step), on
        // which the asymptotic rule can find a spurious flat range: their C is the fit over
        // every point; split contacts and the falls keep an asymptotic range.
        const std::string mode = collisions_of(o.scene);
        if ((mode == "discrete" || mode == "swept") != (o.axis == "all")) continue;
        if (!(o.line.slope > 0.0)) continue;
        double t_end = nan_v;
        for (const Case& c : cases)
            if (c.name == o.scene) t_end = c.t_end;
        const double p = o.line.slope;
        auto dt_for = [&](double tol) { return std::pow(tol / o.c(), 1.0 / p); };
        // The tolerances whose dt lies beyond the fitted range: extrapolations of the power law.
        std::string outside;
        for (const auto& [tol, name] : {std::pair{1.0, "1m"}, {0.01, "1cm"}, {0.001, "1mm"}})
            if (dt_for(tol) > o.x_max * (1 + 1e-9) || dt_for(tol) < o.x_min * (1 - 1e-9))
                outside += (outside.empty() ? "" : " ") + std::string(name);
        std::fprintf(f, "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,m/s^%s,%d,%s,%s,%s,%s,%s,%s\n", o.scene.c_str(),
                     collisions_of(o.scene).c_str(), o.integrator.c_str(), o.axis.c_str(), o.yardstick.c_str(),
                     num(t_end).c_str(), num(p).c_str(), num(o.line.se_slope).c_str(), num(o.c()).c_str(),
                     num(o.se_c()).c_str(), fixed(p, 2).c_str(), o.points, num(o.x_min).c_str(), num(o.x_max).c_str(),
                     num(dt_for(1.0)).c_str(), num(dt_for(0.01)).c_str(), num(dt_for(0.001)).c_str(), outside.c_str());
    }
}

// Two rows per fit (its line at both ends of its range), blank-line separated, for gnuplot.
void write_fit_lines(std::FILE* f, const std::vector<OrderFit>& fits) {
    std::fputs("scene,integrator,scalar,h,error\n", f);
    for (const OrderFit& o : fits) {
        if (std::isnan(o.line.slope) || o.axis != "dt") continue;
        for (double x : {o.x_min, o.x_max})
            std::fprintf(f, "%s,%s,%s,%s,%s\n", o.scene.c_str(), o.integrator.c_str(), o.scalar.c_str(), num(x).c_str(),
                         num(std::exp(o.line.intercept + o.line.slope * std::log(x))).c_str());
        std::fputs("\n", f);
    }
}

void write_references(std::FILE* f, const std::vector<Case>& cases, const std::vector<ReferenceRun>& refs) {
    std::fputs("scene,t_end,rtol,atol,estimate_position,estimate_velocity,closed_form_error,steps,rhs_evals\n", f);
    for (std::size_t i = 0; i < cases.size(); ++i)
        std::fprintf(f, "%s,%s,%s,%s,%s,%s,%s,%ld,%ld\n", cases[i].name.c_str(), num(cases[i].t_end).c_str(),
                     num(reference_rtol).c_str(), num(1e-12).c_str(), num(refs[i].estimate).c_str(),
                     num(refs[i].estimate_velocity).c_str(), num(refs[i].closed_form).c_str(), refs[i].stats.steps,
                     refs[i].stats.rhs_evals);
}

// ------------------------------------------------------------------------ figures

const OrderFit* find_fit(const std::vector<OrderFit>& fits, const std::string& scene, const std::string& integrator,
                         const std::string& axis = "dt", const std::string& scalar = "double") {
    for (const OrderFit& o : fits)
        if (o.scene == scene && o.integrator == integrator && o.axis == axis && o.scalar == scalar) return &o;
    return nullptr;
}

void add_order_figures(StudySummary& s, const std::vector<OrderFit>& fits) {
    for (IntegratorKind kind : all_integrators) {
        const std::string n = to_string(kind);
        for (const char* scene : {"drag", "free"}) {
            const OrderFit* o = find_fit(fits, scene, n);
            const std::string what = std::string(scene) == "drag" ? "drag fall (m = 1 kg, r = 0.1 m, from rest)"
                                                                  : "free fall (gravity only)";
            const std::string axis = kind == IntegratorKind::adaptive
                                         ? "the mean time per step-doubling attempt (tolerance swept at dt = 0.1 s)"
                                         : "dt";
            s.add("observed_order_" + n + "_" + scene, o->line.slope, "1",
                  "least-squares slope of log(max position error) on log(" + axis + ") over the asymptotic range, " +
                      n + ", " + what + "; NaN: " + (o->note.empty() ? "-" : o->note));
            s.add("observed_order_uncertainty_" + n + "_" + scene, o->line.se_slope, "1",
                  "standard uncertainty of that slope, sqrt(SSR/(n-2)/Sxx)");
            s.add("observed_order_points_" + n + "_" + scene, o->points, "1", "points in that asymptotic range");
            s.add("observed_order_dt_min_" + n + "_" + scene, o->x_min, "s", "smallest step of that range");
            s.add("observed_order_dt_max_" + n + "_" + scene, o->x_max, "s", "largest step of that range");
            if (kind == IntegratorKind::adaptive) continue;
            s.add("error_constant_" + n + "_" + scene, o->c(), "m/s^p",
                  "C of max position error = C dt^p over that range (p the observed order), " + n + ", " + what);
            s.add("error_constant_uncertainty_" + n + "_" + scene, o->se_c(), "m/s^p",
                  "standard uncertainty of C, C se(log C)");
        }
        const OrderFit* im = find_fit(fits, "impact", n, "all");
        s.add("impact_error_slope_" + n, im->line.slope, "1",
              "least-squares slope of log(max position error) on log(dt) over every resolved point of the bouncing "
              "drop (10 m, e = 0.6): not an asymptotic order, the contact's place within a step scatters it");
        for (CollisionMode m : {CollisionMode::discrete, CollisionMode::swept, CollisionMode::split}) {
            if (kind == IntegratorKind::book && m != CollisionMode::discrete) continue;
            const std::string mode = to_string(m), sfx = mode_suffix(m);
            if (m != CollisionMode::discrete) {
                const OrderFit* is = find_fit(fits, "impact" + sfx, n, "all");
                s.add("impact_error_slope_" + n + "_" + mode, is->line.slope, "1",
                      "the same slope with " + mode + " contacts (NaN: " +
                          (is->note.empty() ? "-" : is->note + "; heun and rk4 with split contacts are exact here") +
                          ")");
            }
            if (m == CollisionMode::split) {
                // Discrete and swept errors move in plateaus (the contact's place in the step), on
                // which the asymptotic rule finds a flat "range": their slope is the plain fit.
                const OrderFit* da = find_fit(fits, "drag_bounce" + sfx, n);
                s.add("drag_bounce_order_" + n + "_" + mode, da->line.slope, "1",
                      "observed order (asymptotic-range rule) through the impacts of the drop with drag and 2 m/s "
                      "sideways (10 m, e = 0.6, 4.5 s, three bounces), split contacts; NaN: " +
                          (da->note.empty() ? "-" : da->note));
                s.add("drag_bounce_order_points_" + n + "_" + mode, da->points, "1", "points in that asymptotic range");
            }
            const OrderFit* dp = find_fit(fits, "drag_bounce" + sfx, n, "all");
            s.add("drag_bounce_slope_" + n + "_" + mode, dp->line.slope, "1",
                  "least-squares slope of log(max position error) on log(dt) over every resolved point of the drop "
                  "with drag and 2 m/s sideways (10 m, e = 0.6, 4.5 s), " + mode + " contacts");
            // Split keeps the integrator's order: its C is that of the asymptotic fit.
            const OrderFit* cf = m == CollisionMode::split ? find_fit(fits, "drag_bounce" + sfx, n) : dp;
            s.add("error_constant_" + n + "_drag_bounce_" + mode, cf->c(), "m/s^p",
                  "C of max position error = C dt^p through the impacts of that drop, " + mode + " contacts (p: " +
                      (m == CollisionMode::split ? "the observed order" : "the slope over every resolved point") + ")");
        }
    }
    const OrderFit* tol = find_fit(fits, "drag", "adaptive", "tolerance");
    s.add("observed_tolerance_exponent_adaptive_drag", tol->line.slope, "1",
          "slope of log(max position error) on log(tolerance), adaptive on the drag fall, asymptotic-range rule "
          "(expected 1/2: the step-doubling step is h ~ sqrt(tol) and the error ~ h)");
    s.add("observed_tolerance_exponent_uncertainty_adaptive_drag", tol->line.se_slope, "1", "its standard uncertainty");
}

// The drag fall's scales and the leading error coefficients of the two Euler schemes.
struct DragFall {
    double t_end = nan_v, vt = nan_v;  // s, m/s
    drag_fall_error::Coefficients coef;
};

DragFall drag_fall_analysis(const Case& drag) {
    const Plan<double> plan = compile_plan<double>(drag.scene);
    DragFall d;
    d.t_end = drag.t_end;
    const double k = drag_constant(plan.drag->half_rho, plan.props.area[0], plan.drag->cd);
    d.vt = closed_form::terminal_speed(plan.props.mass[0], g_abs, k);
    d.coef = drag_fall_error::leading_coefficients(d.vt, g_abs, uniform_sample_times(drag.t_end, drag.spacing));
    return d;
}

// The book's and explicit Euler's drag-fall errors at the smallest dt both resolve
// against the closed form, or at the given dt.
struct ErrorPair {
    double dt = nan_v, book = nan_v, euler = nan_v;
};

ErrorPair error_pair(std::vector<Point>& pts, double at = nan_v) {
    ErrorPair e;
    for (const Point* b : series_of(pts, "drag", IntegratorKind::book, ScalarKind::f64))
        for (const Point* x : series_of(pts, "drag", IntegratorKind::euler, ScalarKind::f64))
            if (b->dt == x->dt && b->yard_ok && x->yard_ok && b->stable && x->stable &&
                (std::isnan(at) ? std::isnan(e.dt) || b->dt < e.dt : std::fabs(b->dt - at) < 1e-12))
                e = {b->dt, b->yard_error, x->yard_error};
    return e;
}

void add_drag_fall_figures(StudySummary& s, const std::vector<OrderFit>& fits, const DragFall& df,
                           std::vector<Point>& pts) {
    s.add("drag_fall_terminal_speed", df.vt, "m/s", "vt = sqrt(m g / k) of the drag fall (k = ½ρCdA)");
    s.add("euler_leading_coefficient_predicted", df.coef.explicit_euler, "m/s",
          "explicit Euler on the drag fall: max over the samples of |h vt (tanh(s)/2 - G(s))| / h (studies/drag_fall_error.h)");
    s.add("symplectic_leading_coefficient_predicted", df.coef.semi_implicit, "m/s",
          "semi-implicit Euler (the book's): max over the samples of |h vt (tanh(s)/2 + G(s))| / h");
    s.add("symplectic_over_euler_predicted", df.coef.ratio(), "1", "their ratio");
    const OrderFit* be = find_fit(fits, "drag", "book");
    const OrderFit* ee = find_fit(fits, "drag", "euler");
    s.add("symplectic_over_euler_fitted", be->c() / ee->c(), "1",
          "fitted error constants C (book over explicit Euler) on the drag fall, closed-form yardstick (their fitted "
          "orders differ slightly, so this mixes in the higher-order terms)");
    const ErrorPair small = error_pair(pts);
    s.add("symplectic_over_euler_measured", small.book / small.euler, "1",
          "book over explicit Euler max position error at the smallest dt of the drag-fall sweep (" + fmt(small.dt) +
              " s), where the leading term dominates");
}

void add_reference_figures(StudySummary& s, const std::vector<Case>& cases, const std::vector<ReferenceRun>& refs) {
    double worst = 0.0, worst_cf = 0.0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        worst = std::max(worst, refs[i].estimate);
        worst_cf = std::max(worst_cf, refs[i].closed_form);
        s.add("reference_error_estimate_" + cases[i].name, refs[i].estimate, "m",
              "max position error of the reference (CVODE Adams, rtol = atol = 1e-12) against the same run at 100x "
              "tighter tolerance, " + cases[i].name + " scene");
        s.add("reference_closed_form_error_" + cases[i].name, refs[i].closed_form, "m",
              "max position error of the reference against the closed form, " + cases[i].name + " scene");
    }
    s.add("reference_error_estimate_max", worst, "m", "largest reference error estimate over the three scenes");
    s.add("reference_closed_form_error_max", worst_cf, "m",
          "largest deviation of the reference from the closed forms over the three scenes");
}

struct FloatFloor {
    double error = nan_v, dt = nan_v, double_error = nan_v;
};

FloatFloor float_floor(std::vector<Point>& fpts, std::vector<Point>& dpts, IntegratorKind kind) {
    FloatFloor ff;
    for (const Point* p : series_of(fpts, "drag", kind, ScalarKind::f32))
        if (p->stable && (std::isnan(ff.error) || p->err.max_position_error < ff.error)) {
            ff.error = p->err.max_position_error;
            ff.dt = p->dt;
        }
    for (const Point* p : series_of(dpts, "drag", kind, ScalarKind::f64))
        if (std::fabs(p->dt - ff.dt) < 1e-12 * ff.dt && p->resolved) ff.double_error = p->err.max_position_error;
    return ff;
}

// ------------------------------------------------------------------------ prose

std::string order_text(const OrderFit* o) {
    if (!o || std::isnan(o->line.slope)) return "none";
    return plus_minus(o->line.slope, o->line.se_slope) + " (dt " + fmt(o->x_min) + "-" + fmt(o->x_max) + " s, " +
           std::to_string(o->points) + " points)";
}

// Largest relative difference between two integrators' errors on a scene, over the dt
// both resolved (NaN when they share none), and the dt where it is.
double largest_difference(std::vector<Point>& pts, const std::string& scene, IntegratorKind a, IntegratorKind b,
                          double* at = nullptr) {
    double worst = nan_v;
    for (const Point* p : series_of(pts, scene, a, ScalarKind::f64))
        for (const Point* q : series_of(pts, scene, b, ScalarKind::f64))
            if (p->dt == q->dt && p->stable && q->stable && p->yard_ok && q->yard_ok) {
                const double d = std::fabs(p->yard_error / q->yard_error - 1.0);
                if (std::isnan(worst) || d > worst) {
                    worst = d;
                    if (at) *at = p->dt;
                }
            }
    return worst;
}

std::string range_rule_text() {
    return "the asymptotic range: errors against the closed form at least 100x the random-walk round-off estimate "
           "u sqrt(N) (Y + V T), then the longest run of neighbouring points whose local slopes stay within 0.1 of "
           "their mean";
}

std::string constant_text(const OrderFit* o, const char* unit) {
    if (!o || std::isnan(o->line.slope)) return "none";
    const double dt = std::pow(0.01 / o->c(), 1.0 / o->line.slope);
    const bool beyond = dt > o->x_max * (1 + 1e-9) || dt < o->x_min * (1 - 1e-9);
    return fmt(o->c(), 3) + " " + unit + " (p = " + fixed(o->line.slope, 3) + ", dt for 1 cm " + fmt(dt, 2) + " s" +
           (beyond ? ", beyond the fitted dt " + fmt(o->x_min, 2) + "-" + fmt(o->x_max, 2) + " s: an extrapolation" : "") +
           ")";
}

void add_findings(StudySummary& s, const std::vector<OrderFit>& fits, const FloatFloor& fb, std::vector<Point>& pts,
                  const DragFall& df) {
    s.findings.push_back("Observed orders on the drag fall (m = 1 kg, r = 0.1 m, from rest, " + fmt(df.t_end, 3) +
                         " s), measured against its closed form y = y0 - (vt²/g) ln cosh(g t/vt) over " +
                         range_rule_text() + ": RK4 " + order_text(find_fit(fits, "drag", "rk4")) + ", Heun " +
                         order_text(find_fit(fits, "drag", "heun")) + ", the book's scheme " +
                         order_text(find_fit(fits, "drag", "book")) + ", explicit Euler " +
                         order_text(find_fit(fits, "drag", "euler")) + ".");
    s.findings.push_back("Error constants of err = C dt^p (max position error over the " + fmt(df.t_end, 3) +
                         " s drag fall; dt for a tolerance tol is (tol/C)^(1/p), table stability-error-constants.csv): "
                         "book " + constant_text(find_fit(fits, "drag", "book"), "m/s") + ", explicit Euler " +
                         constant_text(find_fit(fits, "drag", "euler"), "m/s") + ", Heun " +
                         constant_text(find_fit(fits, "drag", "heun"), "m/s²") + ", RK4 " +
                         constant_text(find_fit(fits, "drag", "rk4"), "m/s⁴") + ". Through the impacts of the drop "
                         "with drag: RK4 discrete " + constant_text(find_fit(fits, "drag_bounce", "rk4", "all"), "m/s^p") +
                         ", swept " + constant_text(find_fit(fits, "drag_bounce_swept", "rk4", "all"), "m/s^p") +
                         ", split " + constant_text(find_fit(fits, "drag_bounce_split", "rk4"), "m/s⁴") +
                         "; Heun split " + constant_text(find_fit(fits, "drag_bounce_split", "heun"), "m/s²") +
                         "; the book's scheme (discrete) " +
                         constant_text(find_fit(fits, "drag_bounce", "book", "all"), "m/s^p") + ".");
    const ErrorPair small = error_pair(pts), large = error_pair(pts, 0.1);
    const double measured = large.book / large.euler;
    s.findings.push_back(
        "Why explicit Euler is " + fixed(measured, 2) + "x closer than the book's semi-implicit Euler on the drag fall: "
        "both take the same velocity step, which overshoots the speed while drag builds up and puts the particle "
        "ahead (lower) by h vt G(s), G(s) = tanh(s) ln cosh(s) - s + tanh(s) -> 1 - ln 2, s = g t/vt, vt = " +
        fmt(df.vt, 4) + " m/s. The position steps differ: explicit Euler moves by the start-of-step velocity (a left "
        "Riemann sum, behind by h v/2), semi-implicit Euler by the end-of-step velocity (a right sum, ahead by h v/2). "
        "So e_y = h vt (tanh(s)/2 - G(s)) for explicit Euler, where the two parts cancel in part, and -h vt (tanh(s)/2 + "
        "G(s)) for semi-implicit Euler, where they add: over the samples the largest are " +
        fmt(df.coef.explicit_euler, 3) + " m/s x dt (at t = " + fmt(df.coef.t_explicit, 2) + " s) and " +
        fmt(df.coef.semi_implicit, 3) + " m/s x dt (at t = " + fmt(df.coef.t_semi_implicit, 2) +
        " s), a predicted ratio of " + fixed(df.coef.ratio(), 3) + ". Measured err/dt at dt = " + fmt(small.dt, 2) +
        " s: " + fmt(small.euler / small.dt, 4) + " and " + fmt(small.book / small.dt, 4) + " m/s (ratio " +
        fixed(small.book / small.euler, 3) + "); at dt = " + fmt(large.dt, 2) + " s, where higher-order terms still "
        "count, the ratio is " + fixed(measured, 3) + ". Implicit drag (backward Euler on the velocity, then the right sum) has the mirror image of explicit "
        "Euler's error, -h vt (tanh(s)/2 - G(s)): the same size.");
    const double same = largest_difference(pts, "drag", IntegratorKind::book, IntegratorKind::symplectic);
    const double sub = largest_difference(pts, "drag", IntegratorKind::book, IntegratorKind::substep);
    double imp_dt = nan_v;
    const double imp = largest_difference(pts, "drag", IntegratorKind::euler, IntegratorKind::implicit, &imp_dt);
    const double top = std::max(same, sub);
    s.findings.push_back("On the drag fall five methods lie on two lines of the error plot: the book's scheme, "
                         "semi-implicit Euler and drag-limited substeps give " +
                         (top == 0.0 ? std::string("identical errors") : "errors within " + fmt(top, 2) + " (relative)") +
                         " (semi-implicit Euler is the book's update, and the substeps take one step while dt is below "
                         "their drag limit), and explicit Euler and implicit drag differ by at most " +
                         fixed(100.0 * imp, 1) + " % (at dt = " + fmt(imp_dt) + " s; equal to first order, see above).");
    s.findings.push_back("Through impacts (10 m drop with drag, e = 0.6, three bounces) discrete and swept contacts make "
                         "every integrator first order: slope " + s.text("drag_bounce_slope_rk4_discrete") +
                         " for RK4 discrete, " + s.text("drag_bounce_slope_rk4_swept") + " swept, " +
                         s.text("drag_bounce_slope_heun_swept") + " for Heun swept. Split contacts keep each "
                         "integrator's order: Heun " + order_text(find_fit(fits, "drag_bounce_split", "heun")) +
                         ", RK4 " + order_text(find_fit(fits, "drag_bounce_split", "rk4")) +
                         " (down to the reference's floor), semi-implicit Euler " +
                         order_text(find_fit(fits, "drag_bounce_split", "symplectic")) +
                         "; without drag, Heun and RK4 with split contacts are exact (at the reference's floor at "
                         "every dt). The adaptive step (per particle, on position and velocity) has order " +
                         order_text(find_fit(fits, "free", "adaptive")) + " on the free fall.");
    s.findings.push_back("In float the book's scheme stops improving at dt = " + fmt(fb.dt) +
                         " s, where its max position error is " + fmt(fb.error) + " m" +
                         (std::isnan(fb.double_error) ? "" : " (" + fmt(fb.double_error) + " m in double)") + ".");
}

void add_reference_finding(StudySummary& s, double ref_max, double ref_cf) {
    s.findings.push_back("The reference's own error estimate is at most " + fmt(ref_max) +
                         " m and it matches the closed forms within " + fmt(ref_cf) + " m.");
}

std::string explanation(const std::vector<OrderFit>& fits, const FloatFloor& fb, double dt_min, double smoke_limit) {
    const OrderFit* rk4 = find_fit(fits, "drag", "rk4");
    const OrderFit* book = find_fit(fits, "drag", "book");
    return "We dropped one particle with and without air drag and onto the ground, and ran every integrator with time "
           "steps from 0.2 s down to " + fmt(dt_min) + " s, measuring how far it ends up from the exact solution (for the falls) or a very accurate reference solution (for the bounces). "
           "Halving the step halves the error of the book's Euler-type scheme (order " +
           (book ? fixed(book->line.slope, 2) : std::string("?")) +
           ") but divides RK4's by about 16 (order " + (rk4 ? fixed(rk4->line.slope, 2) : std::string("?")) +
           "), so RK4 reaches a given accuracy with far larger steps. Bounces are different: every integrator is only "
           "first order there, because the contact is noticed at the start of a step, not when it happens. In float "
           "the book's scheme cannot get better than about " + fmt(fb.error, 2) + " m however small the step (" +
           fmt(fb.dt, 2) + " s is the best step). Light particles in strong drag, like smoke in wind, need "
           "dt below m/(k v) (k = ½ρCdA the drag constant, v the speed at which drag balances the other forces: " +
           fmt(smoke_limit, 3) + " s for the smoke in the book's constant-force wind). Above it the book's scheme "
           "first swings around the right speed and soon leaves every bound, so for such particles choose the "
           "implicit drag update or drag-limited substeps, which stay stable at any step.";
}

// ------------------------------------------------------------------------ plots

void plot_all(const StudyContext& ctx, StudySummary& s, const FloatFloor& floor, const std::string& coincide) {
    const std::string dir = ctx.out_dir + "/";
    auto csv = [&](const char* name) { return gp_string(dir + name); };
    // Free fall: |error| = g t dt/2 for every Euler-type scheme (explicit Euler falls short by
    // as much as semi-implicit Euler overshoots); Heun and RK4 integrate a quadratic exactly.
    const std::string free_note = "book, euler, symplectic, implicit and substep coincide (|error| = g t dt/2); "
                                  "heun and rk4 are exact (all at the floor)";
    for (const char* scene : {"drag", "free", "impact", "impact_swept", "impact_split", "drag_bounce",
                              "drag_bounce_swept", "drag_bounce_split"})
        study_files::plot(ctx, s, "stability-error.gp", std::string("stability-error-") + scene,
                          {{"data", csv("stability-errors.csv")},
                           {"fits", csv("stability-fit-lines.csv")},
                           {"slopes", csv("stability-local-slopes.csv")},
                           {"scene", gp_string(scene)},
                           {"note", gp_string(std::string(scene) == "drag"   ? coincide
                                              : std::string(scene) == "free" ? free_note
                                                                            : "")}});
    study_files::plot(ctx, s, "stability-adaptive.gp", "stability-adaptive", {{"data", csv("stability-errors.csv")}});
    study_files::plot(ctx, s, "stability-float.gp", "stability-float",
                      {{"data", csv("stability-errors.csv")}, {"floor_dt", num(floor.dt)}, {"floor_error", num(floor.error)}});
}

}  // namespace

StudySummary run_stability_study(const StudyContext& ctx) {
    const Sizes z = sizes_for(ctx.quick);
    StudySummary s;
    const stability_smoke::Sizes smoke_sizes = stability_smoke::sizes_for(ctx.quick);
    Progress progress("stability", 8 + 8 * long(all_integrators.size()) + 2 + stability_smoke::ticks());

    const std::vector<Case> cases = {drag_case(z.t_drag),
                                     free_case(z.t_free),
                                     impact_case(z.t_impact),
                                     impact_case(z.t_impact, CollisionMode::swept),
                                     impact_case(z.t_impact, CollisionMode::split),
                                     drag_bounce_case(z.t_impact, CollisionMode::discrete),
                                     drag_bounce_case(z.t_impact, CollisionMode::swept),
                                     drag_bounce_case(z.t_impact, CollisionMode::split)};
    Sweep& sweep = *ctx.sweep;
    // Every shard needs the references: each run is compared with its case's.
    const std::vector<ReferenceRun> refs = sweep.map<ReferenceRun>(cases.size(), [&](std::size_t i) {
        ReferenceRun r = reference_for(cases[i]);
        progress.tick();
        return r;
    }, Share::every_shard);

    std::vector<Point> pts = convergence_sweep(cases, refs, z, sweep, progress);
    std::vector<Point> fpts = float_sweep(cases[0], refs[0], z, sweep, progress);
    const std::shared_ptr<const stability_smoke::Measured> smoke = stability_smoke::measure(smoke_sizes, sweep, progress);
    if (sweep.partial()) return s;

    std::vector<OrderFit> fits;
    auto by_h = [](const Point& p) { return p.h; };
    for (const Case& c : cases)
        for (IntegratorKind kind : all_integrators) {
            std::vector<Point*> ser = series_of(pts, c.name, kind, ScalarKind::f64);
            OrderFit o = asymptotic_fit(ser, by_h);
            o.scene = c.name; o.integrator = to_string(kind); o.scalar = "double"; o.axis = "dt";
            fits.push_back(o);
            if (is_bounce(c.name)) {
                OrderFit a = plain_fit(ser);
                a.scene = c.name; a.integrator = to_string(kind); a.scalar = "double"; a.axis = "all";
                fits.push_back(a);
            }
            if (kind == IntegratorKind::adaptive) {
                // The table's in_fit marks the dt fit, not this one.
                OrderFit t = asymptotic_fit(ser, [](const Point& p) { return p.tolerance; }, false);
                t.scene = c.name; t.integrator = to_string(kind); t.scalar = "double"; t.axis = "tolerance";
                fits.push_back(t);
            }
        }
    for (IntegratorKind kind : {IntegratorKind::book, IntegratorKind::symplectic}) {
        OrderFit o = asymptotic_fit(series_of(fpts, "drag", kind, ScalarKind::f32), by_h);
        o.scene = "drag"; o.integrator = to_string(kind); o.scalar = "float"; o.axis = "dt";
        fits.push_back(o);
    }

    std::vector<Point> all = pts;
    all.insert(all.end(), fpts.begin(), fpts.end());
    {
        using study_files::open_table;
        write_errors(open_table(ctx, s, "stability-errors.csv").get(), all);
        write_fits(open_table(ctx, s, "stability-fits.csv").get(), fits);
        write_fit_lines(open_table(ctx, s, "stability-fit-lines.csv").get(), fits);
        write_references(open_table(ctx, s, "stability-reference.csv").get(), cases, refs);
        std::vector<std::string> names;
        for (const Case& c : cases) names.push_back(c.name);
        write_local_slopes(open_table(ctx, s, "stability-local-slopes.csv").get(), pts, names);
        write_error_constants(open_table(ctx, s, "stability-error-constants.csv").get(), fits, cases);
    }

    add_order_figures(s, fits);
    add_reference_figures(s, cases, refs);
    const FloatFloor fb = float_floor(fpts, pts, IntegratorKind::book);
    const FloatFloor fs = float_floor(fpts, pts, IntegratorKind::symplectic);
    s.add("float_floor_position_error", std::min(fb.error, fs.error), "m",
          "smallest max position error the book's and the symplectic scheme reach in float on the drag fall, over dt "
          "down to " + fmt(sample_dt / z.float_ks.back()) + " s");
    s.add("float_floor_position_error_book", fb.error, "m", "the book's scheme alone");
    s.add("float_floor_dt_book", fb.dt, "s", "the dt at which the book's float error is smallest (it stops improving)");
    s.add("float_floor_dt_symplectic", fs.dt, "s", "the same for the symplectic scheme");
    s.add("float_floor_double_error_book", fb.double_error, "m", "the book's scheme in double at that dt (NaN: not swept)");

    double ref_max = 0.0, ref_cf = 0.0;
    for (const ReferenceRun& r : refs) { ref_max = std::max(ref_max, r.estimate); ref_cf = std::max(ref_cf, r.closed_form); }
    const DragFall df = drag_fall_analysis(cases[0]);
    add_drag_fall_figures(s, fits, df, pts);
    add_findings(s, fits, fb, pts, df);
    plot_all(ctx, s, fb,
             "five methods on two lines: book = symplectic = substep (identical), euler and implicit within " +
                 fixed(100.0 * largest_difference(pts, "drag", IntegratorKind::euler, IntegratorKind::implicit), 0) +
                 " %");
    const double smoke_limit = stability_smoke::write(ctx, s, smoke_sizes, *smoke);
    add_reference_finding(s, ref_max, ref_cf);
    s.explanation = explanation(fits, fb, sample_dt / z.ks.back(), smoke_limit);
    s.extra["asymptotic_range_rule"] =
        "candidates: stable, and against the closed form (drag and free fall) max error >= 100x the random-walk "
        "round-off estimate u sqrt(N) (Y + V T), against the reference (other scenes) max error >= 10x the "
        "reference estimate and >= the round-off bound u N (Y + V T); local "
        "slopes between neighbouring candidates from the smallest dt up; the range starts at the first two successive "
        "local slopes agreeing within 0.1 and grows to larger dt while each next local slope is within 0.1 of the mean "
        "of those in the range; order = least-squares slope over the range (>= 3 points), uncertainty "
        "sqrt(SSR/(n-2)/Sxx)";
    s.extra["setup"] = "one particle m = 1 kg, r = 0.1 m at (512, 743) m; reference CVODE Adams rtol = atol = 1e-12 "
                       "sampled every 0.1 s; impact: 10 m drop on y = 100 m, e = 0.6; smoke m = 1 g, r = 5 cm";
    return s;
}

}  // namespace eulerlab
