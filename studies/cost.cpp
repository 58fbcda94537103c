// Study 2: what accuracy costs in time (DESIGN.md §4).
//
// Work-precision scene: N particles (200 quick, 500 full) of m = 1 kg, r = 0.1 m, spawned
// in the book's band (x in [412, 612] m, y in [718, 768] m) with velocities uniform in
// [-20, 20]² m/s from the study's seeded generator; gravity and still-air drag, nothing
// else (no ground, no wrap); t_end 5 s (quick) or 10 s (full), samples every 0.1 s.
//
//   error  max position error over every particle and sample against the reference at
//          rtol = atol = 1e-12 (its own estimate, the run at 100x tighter tolerance, is
//          stated; an error below 10x the estimate is not reported: NaN, with the bound);
//   work   counted work per particle per simulated second in the fixed cost model's work
//          units (studies/work_cost.h: particle-steps, force evaluations, contact tests;
//          the reference's steps, right-hand-side and root evaluations). Every decision
//          (the cheapest point, the Pareto front, ratios at equal accuracy) is taken on
//          it, so the study concludes the same on any machine under any load;
//   time   measured, reported beside the work and deciding nothing (README, "Output
//          files": measured columns end in _measured_s, ratios in _measured_ratio).
//          CPU seconds per particle per simulated second: the world is stepped by hand
//          between two clock_gettime(CLOCK_THREAD_CPUTIME_ID) calls (the thread's clock:
//          the sweep runs several configurations at once, studies/sweep.h; run_simulation's
//          own timer reads the clock twice per step, about 3 us, more than a small step
//          costs), each measurement the mean of as many runs as fill a minimum time,
//          repeated R times (3, quick and full) with every configuration measured once per
//          round, so that a slow spell of the shared machine hits them alike. The first
//          round of a run that fills the minimum time by itself is the error run's own
//          timing (the clock read around its steps between samples), not one run more. The table
//          gives the minimum and the median of the R; the CPU plot uses the minimum:
//          noise from other processes only ever adds time.
//   reference  the same scene by the reference solver (CVODE Adams) at rtol = atol from
//          1e-4 to 1e-12, timed by its own per-thread CPU clock (ReferenceStats), with its
//          right-hand-side evaluations per particle per simulated second beside the time.
//
// Pareto front: the points that no other point beats in both error and counted work (an
// error below the resolution counts as the bound: it cannot be ranked below it).
//
// Through impacts (studies/cost_bounce.h) and on the two presets (studies/cost_presets.h):
// the same diagram per integrator and collision mode, split contacts included.
//
// Cost of each effect: the book-code preset (1000 particles, float, book integrator,
// dt = 0.1 s) with its effects added one at a time: none, gravity, + drag, + wind,
// + ground, + obstacles; each ratio is the time per particle-step with the effect over
// the time without it. That an absent effect costs nothing is shown by the ratio of the
// time with the effect ABSENT to the time with it present but doing nothing (drag with
// Cd = 0, wind of speed 0, a ground 10^6 m below, obstacles 10^6 m away, gravity (0, 0)):
// below 1, the absent effect is never computed. These are measured ratios within one run
// (the machine is shared), labelled as measured; no decision rests on them.
#include "studies/cost.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/compare.h"
#include "reference/reference.h"
#include "sim/plan.h"
#include "sim/rng.h"
#include "sim/run.h"
#include "sim/scene_toml.h"
#include "studies/archive_types.h"
#include "studies/cost_bounce.h"
#include "studies/cost_presets.h"
#include "studies/fit.h"
#include "studies/progress.h"
#include "studies/sim_runs.h"
#include "studies/study_files.h"
#include "studies/sweep.h"
#include "studies/work_cost.h"

namespace eulerlab {

namespace {

using study_files::num;

constexpr double sample_dt = 0.1;         // s
constexpr double speed_range = 20.0;      // m/s: initial velocity components in [-20, 20]
constexpr double target_error = 1e-3;     // m: the accuracy asked of "the cheapest point"
constexpr double truth_rtol = 1e-12;
constexpr double resolution_factor = 10.0;
constexpr double ratio_dt = 0.01;         // s: where integrators are compared at equal dt
const double nan_v = std::numeric_limits<double>::quiet_NaN();

const std::vector<IntegratorKind> integrators = {
    IntegratorKind::book, IntegratorKind::euler,    IntegratorKind::symplectic, IntegratorKind::heun,
    IntegratorKind::rk4,  IntegratorKind::adaptive, IntegratorKind::implicit,   IntegratorKind::substep};
const std::vector<double> reference_rtols = {1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12};

std::string fmt(double v, int digits = 3) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

// A ratio as a phrase: whole numbers from 100 up, three digits below.
std::string times_text(double v) {
    if (std::isfinite(v) && v >= 100.0) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.0f", v);
        return buf;
    }
    return fmt(v, 3);
}

struct Sizes {
    int particles;
    double t_end;                   // s
    std::vector<int> ks;            // dt = 0.1/k
    std::vector<double> tolerances; // adaptive, at dt = 0.1 s
    int repeats;
    double min_seconds;             // s: shortest timed measurement
    long long effect_steps;         // steps of the book-code runs
};

Sizes sizes_for(bool quick) {
    if (quick) return {200, 5.0, {1, 2, 5, 10, 20, 50, 100}, {1e-1, 1e-2, 1e-3, 1e-4}, 3, 0.01, 500};
    return {500, 10.0, {1, 2, 4, 5, 10, 20, 25, 50, 100, 200, 500, 1000}, {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6},
            3, 0.02, 3000};
}

double median(std::vector<double> v) {
    if (v.empty()) return nan_v;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double minimum(const std::vector<double>& v) {
    return v.empty() ? nan_v : *std::min_element(v.begin(), v.end());
}

// ------------------------------------------------------------------ work-precision scene

Scene work_scene(const Sizes& z, std::uint64_t seed) {
    Scene s = bare_scene("cost study");
    s.run.t_end = z.t_end;
    s.run.seed = seed;
    s.gravity = GravityDef{};
    s.drag = DragDef{};
    Rng rng = make_rng(seed, RngStream::study);
    for (int i = 0; i < z.particles; ++i) {
        // Argument order of evaluation is unspecified: draw in a fixed order first.
        const double x = rng.uniform_real(412.0, 612.0), y = rng.uniform_real(718.0, 768.0);
        const double vx = rng.uniform_real(-speed_range, speed_range), vy = rng.uniform_real(-speed_range, speed_range);
        add_particle(s, {x, y}, {vx, vy});
    }
    return s;
}

struct WorkPoint {
    std::string method;                 // integrator name, or "reference"
    double dt = nan_v, tolerance = nan_v, rtol = nan_v;
    long long steps = 0, substeps = 0;
    double evals = nan_v;               // force / RHS evaluations per particle per simulated second
    double work = nan_v;                // wu per particle per simulated second (the cost model)
    std::vector<double> times;          // measured s per particle per simulated second, one per repetition
    bool stable = true;
    TrajectoryError err;
    double floor = nan_v;               // m: 10x the reference estimate
    bool resolved = false, pareto = false;
    double t_min() const { return minimum(times); }
    double t_median() const { return median(times); }
    // The error as it can be ranked: below the resolution it is the bound.
    double ranked_error() const { return resolved ? err.max_position_error : floor; }
};

struct Truth {
    Trajectory traj;
    double estimate = nan_v;            // m
    ReferenceStats stats, tight_stats;
};

ReferenceOptions reference_options(double rtol) {
    ReferenceOptions o;
    o.rtol = rtol;
    o.atol = rtol;  // m, m/s: tolerances relative to a 1 m (1 m/s) scale
    return o;
}

template <class A>
void fields(A& a, WorkPoint& p) {
    a(p.method, p.dt, p.tolerance, p.rtol, p.steps, p.substeps, p.evals, p.work, p.times, p.stable, p.err, p.floor,
      p.resolved, p.pareto);
}

template <class A>
void fields(A& a, Truth& t) { a(t.traj, t.estimate, t.stats, t.tight_stats); }

Truth truth_for(const Plan<double>& plan, const std::vector<double>& times) {
    const ReferenceOptions o = reference_options(truth_rtol);
    ReferenceResult r = integrate_reference(plan, times, o);
    const ReferenceErrorEstimate est = reference_error_estimate(plan, times, o, r);
    return {std::move(r.trajectory), est.max_position_error, r.stats, est.tight_stats};
}

struct SimConfig {
    WorkPoint point;
    Plan<double> plan;
};

std::vector<SimConfig> sim_configs(const Scene& base, const Sizes& z) {
    std::vector<SimConfig> out;
    for (IntegratorKind kind : integrators) {
        const bool adaptive = kind == IntegratorKind::adaptive;
        const std::vector<double> tols = adaptive ? z.tolerances : std::vector<double>{nan_v};
        const std::vector<int> ks = adaptive ? std::vector<int>{1} : z.ks;
        for (double tol : tols)
            for (int k : ks) {
                Scene s = base;
                s.run.integrator = kind;
                s.run.dt = sample_dt / k;
                if (adaptive) s.run.adaptive_tolerance = tol;
                SimConfig c{{}, compile_plan<double>(s)};
                c.point.method = to_string(kind);
                c.point.dt = s.run.dt;
                c.point.tolerance = tol;
                out.push_back(std::move(c));
            }
    }
    return out;
}

// Each run's own timing is kept as its first repetition (p.times) when it can be one: the
// run went to t_end and stepped for at least min_seconds, as a timed measurement does.
void measure_sim_errors(std::vector<SimConfig>& cs, const Truth& truth, const Sizes& z, Sweep& sweep,
                        Progress& progress) {
    const std::vector<WorkPoint> measured = sweep.map<WorkPoint>(cs.size(), [&](std::size_t i) {
        const SimConfig& c = cs[i];
        const long long every = std::llround(sample_dt / c.plan.run.dt);
        double stepping = 0.0;
        const sim_runs::Sampled r = sim_runs::sampled_run(c.plan, every, &stepping);
        WorkPoint p = c.point;
        p.steps = r.steps;
        p.substeps = r.substeps;
        const double evals = r.substeps > 0 ? double(r.substeps) : evals_per_step(c.plan.run.integrator) * double(r.steps);
        p.evals = evals / c.plan.run.t_end;
        p.work = plan_work_per_particle_second(c.plan, r.steps, r.substeps);
        p.floor = resolution_factor * truth.estimate;
        p.stable = !r.bad && r.traj.t.size() == truth.traj.t.size();
        if (p.stable) {
            p.err = compare_trajectories(r.traj, truth.traj, c.plan.world);
            p.resolved = p.err.max_position_error >= p.floor;
            if (stepping >= z.min_seconds)
                p.times.push_back(stepping / (double(c.plan.particle_count()) * c.plan.run.t_end));
        }
        progress.tick();
        return p;
    });
    for (std::size_t i = 0; i < cs.size(); ++i) cs[i].point = measured[i];
}

std::vector<WorkPoint> reference_points(const Plan<double>& plan, const std::vector<double>& times,
                                        const Truth& truth, const Sizes& z, Sweep& sweep, Progress& progress) {
    const double per = double(plan.particle_count()) * plan.run.t_end;
    const std::size_t n = reference_rtols.size();
    // Item rep * n + i: tolerance i in repetition rep (the first repetition measures too).
    const std::vector<WorkPoint> runs = sweep.map<WorkPoint>(std::size_t(z.repeats) * n, [&](std::size_t j) {
        const std::size_t rep = j / n, i = j % n;
        const ReferenceResult r = integrate_reference(plan, times, reference_options(reference_rtols[i]));
        WorkPoint p;
        p.times.push_back(r.stats.cpu_seconds / per);
        progress.tick();
        if (rep > 0) return p;
        p.method = "reference";
        p.rtol = reference_rtols[i];
        p.steps = r.stats.steps;
        p.evals = double(r.stats.rhs_evals) / per;
        p.work = work_units(r.stats) / per;
        p.floor = resolution_factor * truth.estimate;
        // At truth_rtol this is the yardstick's own run: error 0, below the resolution
        // like every other point there (its estimate is reference_truth_error_estimate).
        p.err = compare_trajectories(r.trajectory, truth.traj, plan.world);
        p.resolved = p.err.max_position_error >= p.floor;
        return p;
    });
    std::vector<WorkPoint> pts(runs.begin(), runs.begin() + std::ptrdiff_t(n));
    for (std::size_t j = n; j < runs.size(); ++j)
        if (!runs[j].times.empty()) pts[j % n].times.push_back(runs[j].times.front());  // empty: another shard's
    return pts;
}

// Interleaved repetitions: every configuration once per round (item rep * n + i). Round 0
// of a configuration whose error run timed itself (measure_sim_errors) is that timing:
// item i of round 0 lands on the shard that ran item i of the error sweep.
void time_sim_configs(std::vector<SimConfig>& cs, const Sizes& z, Sweep& sweep, Progress& progress) {
    const std::size_t n = cs.size();
    const std::vector<std::pair<double, bool>> t = sweep.map<std::pair<double, bool>>(
        std::size_t(z.repeats) * n, [&](std::size_t j) {
            progress.tick();
            if (j < n && !cs[j].point.times.empty()) return std::pair(cs[j].point.times.front(), true);
            const Plan<double>& plan = cs[j % n].plan;
            const sim_runs::Timed r = sim_runs::timed_run(plan, z.min_seconds);
            return std::pair(r.seconds / (double(plan.particle_count()) * plan.run.t_end), r.stable);
        });
    for (SimConfig& c : cs) c.point.times.clear();
    for (std::size_t j = 0; j < t.size(); ++j) {
        WorkPoint& p = cs[j % n].point;
        p.times.push_back(t[j].first);
        p.stable = p.stable && t[j].second;
    }
}

void mark_pareto(std::vector<WorkPoint>& pts) {
    for (WorkPoint& p : pts) {
        if (!p.stable) continue;
        p.pareto = true;
        for (const WorkPoint& q : pts) {
            if (&q == &p || !q.stable) continue;
            const bool no_worse = q.work <= p.work && q.ranked_error() <= p.ranked_error();
            const bool better = q.work < p.work || q.ranked_error() < p.ranked_error();
            if (no_worse && better) {
                p.pareto = false;
                break;
            }
        }
    }
}

const WorkPoint* find_point(const std::vector<WorkPoint>& pts, const std::string& method, double dt) {
    for (const WorkPoint& p : pts)
        if (p.method == method && std::fabs(p.dt - dt) < 1e-12) return &p;
    return nullptr;
}

// The cheapest (least counted work) point of a method whose max error is at most the
// target; the empty method means any.
const WorkPoint* cheapest_meeting(const std::vector<WorkPoint>& pts, const std::string& method) {
    const WorkPoint* best = nullptr;
    for (const WorkPoint& p : pts)
        if ((method.empty() || p.method == method) && p.stable && p.ranked_error() <= target_error &&
            (!best || p.work < best->work))
            best = &p;
    return best;
}

// For a method that never meets the target: the work it would take, extrapolated along
// the line through its two most accurate resolved points in log(work)-log(error) (a power
// law, which is what a fixed-order method follows in its asymptotic range). An estimate,
// labelled as one; NaN when the method meets the target or has fewer than two points.
double extrapolated_work(const std::vector<WorkPoint>& pts, const std::string& method) {
    if (cheapest_meeting(pts, method)) return nan_v;
    std::vector<const WorkPoint*> r;
    for (const WorkPoint& p : pts)
        if (p.method == method && p.stable && p.resolved) r.push_back(&p);
    std::sort(r.begin(), r.end(),
              [](const WorkPoint* a, const WorkPoint* b) { return a->err.max_position_error < b->err.max_position_error; });
    if (r.size() < 2) return nan_v;
    // work = C error^p through the two points (fit::power of work on error).
    const fit::Power pw = fit::power({r[0]->err.max_position_error, r[1]->err.max_position_error},
                                     {r[0]->work, r[1]->work});
    if (!(pw.p < 0.0)) return nan_v;
    return pw.at(target_error);
}

// An error as a phrase: the value, or "below" the bound when it is not resolved.
std::string error_text(const WorkPoint& p) {
    return p.resolved ? fmt(p.err.max_position_error) + " m" : "below " + fmt(p.floor) + " m (the resolution)";
}

// ------------------------------------------------------------------ cost of each effect

struct EffectConfig {
    std::string name, effects;
    Plan<float> plan;
    std::vector<double> times;   // ns per particle-step, one per repetition
    double t_min() const { return minimum(times); }
};

Scene strip_effects(Scene s) {
    s.gravity.reset();
    s.drag.reset();
    s.wind.reset();
    s.ground.reset();
    s.obstacles.reset();
    s.obstacle.clear();
    return s;
}

std::vector<EffectConfig> effect_configs(const Sizes& z, std::uint64_t seed) {
    const Scene preset = load_scene_file(scenes_source_dir() + "/book-code.toml");
    Scene base = strip_effects(preset);
    base.run.t_end = double(z.effect_steps) * preset.run.dt;
    base.run.seed = seed;
    std::vector<std::pair<std::string, Scene>> scenes;
    auto add = [&](const std::string& name, const Scene& s) { scenes.emplace_back(name, s); };
    Scene s = base;
    add("none", s);
    s.gravity = preset.gravity;
    add("gravity", s);
    s.drag = preset.drag;
    add("+drag", s);
    s.wind = preset.wind;
    add("+wind", s);
    s.ground = preset.ground;
    add("+ground", s);
    s.obstacles = preset.obstacles;
    add("+obstacles", s);
    // Present but doing nothing, beside the same scene with the effect absent.
    Scene z0 = base;
    z0.gravity = GravityDef{{0.0, 0.0}};
    add("gravity_zero", z0);
    Scene d0 = base;
    d0.gravity = preset.gravity;
    d0.drag = DragDef{preset.drag->air_density, 0.0};
    add("drag_zero", d0);
    Scene w0 = base;
    w0.gravity = preset.gravity;
    w0.drag = preset.drag;
    w0.wind = preset.wind;
    w0.wind->speed = 0.0;
    add("wind_zero", w0);
    Scene g0 = w0;
    g0.wind = preset.wind;
    g0.ground = GroundDef{-1e6, preset.ground->restitution};
    add("ground_far", g0);
    Scene o0 = g0;
    o0.ground = preset.ground;
    o0.obstacles = preset.obstacles;
    o0.obstacles->region_min = {1e6, 1e6};
    o0.obstacles->region_max = {1e6 + 400.0, 1e6 + 184.0};
    add("obstacles_far", o0);
    std::vector<EffectConfig> out;
    for (auto& [name, sc] : scenes) {
        sc.run.scalar = ScalarKind::f32;
        out.push_back({name, "", compile_plan<float>(sc), {}});
    }
    return out;
}

void time_effects(std::vector<EffectConfig>& cs, const Sizes& z, Sweep& sweep, Progress& progress) {
    const std::size_t n = cs.size();
    const std::vector<double> t = sweep.map<double>(std::size_t(z.repeats) * n, [&](std::size_t j) {
        const EffectConfig& c = cs[j % n];
        const sim_runs::Timed r = sim_runs::timed_run(c.plan, z.min_seconds);
        progress.tick();
        return 1e9 * r.seconds / (double(c.plan.particle_count()) * double(z.effect_steps));
    });
    for (std::size_t j = 0; j < t.size(); ++j) cs[j % n].times.push_back(t[j]);
}

const EffectConfig& effect(const std::vector<EffectConfig>& cs, const std::string& name) {
    for (const EffectConfig& c : cs)
        if (c.name == name) return c;
    throw std::logic_error("cost study: no effect configuration " + name);
}

struct EffectRatio {
    std::string effect, with, without;
    double ratio = nan_v;
};

std::vector<EffectRatio> effect_ratios(const std::vector<EffectConfig>& cs) {
    const std::vector<std::array<std::string, 3>> pairs = {{"gravity", "gravity", "none"}, {"drag", "+drag", "gravity"},
                                                           {"wind", "+wind", "+drag"},      {"ground", "+ground", "+wind"},
                                                           {"obstacles", "+obstacles", "+ground"}};
    std::vector<EffectRatio> out;
    for (const auto& [e, with, without] : pairs)
        out.push_back({e, with, without, effect(cs, with).t_min() / effect(cs, without).t_min()});
    return out;
}

std::vector<EffectRatio> absent_ratios(const std::vector<EffectConfig>& cs) {
    const std::vector<std::array<std::string, 3>> pairs = {{"gravity", "none", "gravity_zero"},
                                                           {"drag", "gravity", "drag_zero"},
                                                           {"wind", "+drag", "wind_zero"},
                                                           {"ground", "+wind", "ground_far"},
                                                           {"obstacles", "+ground", "obstacles_far"}};
    std::vector<EffectRatio> out;
    for (const auto& [e, absent, idle] : pairs)
        out.push_back({e, absent, idle, effect(cs, absent).t_min() / effect(cs, idle).t_min()});
    return out;
}

// ------------------------------------------------------------------ tables

// Measured columns end in _measured_s (README, "Output files"); the rest is the same on
// any machine under any load. The front is by counted work, so it is among the latter.
void write_work(std::FILE* f, const std::vector<WorkPoint>& pts) {
    std::fputs("method,dt,tolerance,rtol,steps,substeps,evals_per_particle_second,work_wu,time_min_measured_s,repeats,"
               "stable,max_error,rms_error,final_error,bound,resolved,pareto,time_median_measured_s\n", f);
    for (const WorkPoint& p : pts) {
        const bool shown = p.stable && p.resolved;
        std::fprintf(f, "%s,%s,%s,%s,%lld,%lld,%s,%s,%s,%zu,%d,%s,%s,%s,%s,%d,%d,%s\n", p.method.c_str(),
                     num(p.dt).c_str(), num(p.tolerance).c_str(), num(p.rtol).c_str(), p.steps, p.substeps,
                     num(p.evals).c_str(), num(p.work).c_str(), num(p.t_min()).c_str(), p.times.size(),
                     int(p.stable), num(shown ? p.err.max_position_error : nan_v).c_str(),
                     num(shown && p.err.rms_position_error >= p.floor ? p.err.rms_position_error : nan_v).c_str(),
                     num(shown && p.err.final_position_error >= p.floor ? p.err.final_position_error : nan_v).c_str(),
                     num(p.stable && !p.resolved ? p.floor : nan_v).c_str(), int(p.resolved), int(p.pareto),
                     num(p.t_median()).c_str());
    }
}

// The front in order of counted work, as a staircase-free polyline for the plot.
void write_pareto(std::FILE* f, std::vector<WorkPoint> pts) {
    std::fputs("method,dt,tolerance,rtol,work_wu,error\n", f);
    std::stable_sort(pts.begin(), pts.end(), [](const WorkPoint& a, const WorkPoint& b) { return a.work < b.work; });
    for (const WorkPoint& p : pts)
        if (p.pareto)
            std::fprintf(f, "%s,%s,%s,%s,%s,%s\n", p.method.c_str(), num(p.dt).c_str(), num(p.tolerance).c_str(),
                         num(p.rtol).c_str(), num(p.work).c_str(), num(p.ranked_error()).c_str());
}

void write_effects(std::FILE* f, const std::vector<EffectConfig>& cs) {
    std::fputs("config,particles,steps,time_per_particle_step_min_measured_ns,time_per_particle_step_median_measured_ns,"
               "repeats\n", f);
    for (const EffectConfig& c : cs)
        std::fprintf(f, "%s,%zu,%s,%s,%s,%zu\n", c.name.c_str(), c.plan.particle_count(),
                     num(double(*step_count(c.plan.run.t_end, c.plan.run.dt))).c_str(), num(c.t_min()).c_str(),
                     num(median(c.times)).c_str(), c.times.size());
}

void write_ratios(std::FILE* f, const std::vector<EffectRatio>& added, const std::vector<EffectRatio>& absent) {
    std::fputs("kind,effect,numerator,denominator,time_measured_ratio\n", f);
    for (const EffectRatio& r : added)
        std::fprintf(f, "added,%s,%s,%s,%s\n", r.effect.c_str(), r.with.c_str(), r.without.c_str(), num(r.ratio).c_str());
    for (const EffectRatio& r : absent)
        std::fprintf(f, "absent,%s,%s,%s,%s\n", r.effect.c_str(), r.with.c_str(), r.without.c_str(), num(r.ratio).c_str());
}

// ------------------------------------------------------------------ figures, prose

void add_work_figures(StudySummary& s, const std::vector<WorkPoint>& pts, const Truth& truth) {
    int front = 0;
    for (const WorkPoint& p : pts) front += p.pareto;
    s.add("pareto_front_size", front, "1",
          "points of the work-precision diagram (every integrator and dt, the reference at every rtol) that no "
          "other point beats in both max position error and counted work (the cost model)");
    s.add("reference_truth_error_estimate", truth.estimate, "m",
          "the yardstick (reference at rtol = atol = 1e-12) against itself at 100x tighter tolerance");
    const WorkPoint* book = find_point(pts, "book", ratio_dt);
    for (IntegratorKind k : {IntegratorKind::euler, IntegratorKind::symplectic, IntegratorKind::heun,
                             IntegratorKind::rk4, IntegratorKind::implicit, IntegratorKind::substep}) {
        const WorkPoint* p = find_point(pts, to_string(k), ratio_dt);
        s.add(std::string("work_ratio_") + to_string(k) + "_vs_book", p->work / book->work, "1",
              std::string("counted work (the cost model) of ") + to_string(k) + " over the book's at equal dt = 0.01 s");
        s.add(std::string("time_ratio_") + to_string(k) + "_vs_book_measured_ratio", p->t_min() / book->t_min(), "1",
              std::string("measured CPU time of ") + to_string(k) + " over the book's at equal dt = 0.01 s (minimum of "
              "the repetitions, measured interleaved in one run; reported, not decided on)");
    }
    std::vector<std::string> methods;
    for (IntegratorKind k : integrators) methods.push_back(to_string(k));
    methods.push_back("reference");
    for (const std::string& m : methods) {
        const WorkPoint* c = cheapest_meeting(pts, m);
        s.add("error_at_cheapest_1mm_" + m, c ? c->ranked_error() : nan_v, "m",
              "max position error at the point of " + m + " with the least counted work whose error is at most "
              "1e-3 m (NaN: none in the sweep)");
        s.add("work_at_cheapest_1mm_" + m, c ? c->work : nan_v, "wu",
              "its counted work per particle per simulated second (the cost model)");
        s.add("time_at_cheapest_1mm_" + m + "_measured_s", c ? c->t_min() : nan_v, "s",
              "its measured CPU time per particle per simulated second (minimum of the repetitions; reported, not "
              "decided on)");
        const bool ref = m == "reference";
        const bool adaptive = m == "adaptive";
        s.add(std::string(ref ? "rtol" : adaptive ? "tolerance" : "dt") + "_at_cheapest_1mm_" + m,
              c ? (ref ? c->rtol : adaptive ? c->tolerance : c->dt) : nan_v, ref ? "1" : adaptive ? "m/s" : "s",
              ref ? "its rtol" : adaptive ? "its tolerance" : "its dt");
        s.add("work_1mm_extrapolated_" + m, extrapolated_work(pts, m), "wu",
              "for a method that does not reach 1e-3 m in the sweep: the counted work per particle per simulated "
              "second it would need, extrapolated along the power law through its two most accurate points (an "
              "estimate; NaN when it reaches 1e-3 m)");
    }
    for (double rtol : {1e-8, 1e-10, 1e-12}) {
        for (const WorkPoint& p : pts)
            if (p.method == "reference" && p.rtol == rtol) {
                const std::string tag = rtol == 1e-8 ? "1e_8" : rtol == 1e-10 ? "1e_10" : "1e_12";
                s.add("reference_rhs_evals_per_particle_second_rtol_" + tag, p.evals, "1/s",
                      "right-hand-side evaluations of the reference per particle per simulated second at rtol = atol = " +
                          fmt(rtol));
                s.add("reference_error_rtol_" + tag, p.ranked_error(), "m",
                      "the reference's max position error at that rtol against the yardstick (bound if unresolved)");
            }
    }
}

void add_effect_figures(StudySummary& s, const std::vector<EffectRatio>& added, const std::vector<EffectRatio>& absent) {
    for (const EffectRatio& r : added)
        s.add("effect_time_ratio_" + r.effect + "_measured_ratio", r.ratio, "1",
              "book-code preset (1000 particles, float, book integrator): measured time per particle-step with " +
                  r.effect + " (" + r.with + ") over without it (" + r.without + ")");
    double worst = 0.0;
    for (const EffectRatio& r : absent) {
        s.add("absent_effect_time_ratio_" + r.effect + "_measured_ratio", r.ratio, "1",
              "measured time with " + r.effect + " absent (" + r.with + ") over the same scene with it present but "
              "doing nothing (" + r.without + "); below 1: the absent effect is not computed");
        if (r.effect != "gravity") worst = std::max(worst, r.ratio);
    }
    s.add("absent_effect_time_ratio_measured_ratio", worst, "1",
          "largest of those ratios over drag, wind, ground and obstacles (gravity is apart: its stage assigns the "
          "force sum, so an absent gravity assigns zeros at the same cost)");
}

std::string method_label(const WorkPoint& p) {
    if (p.method == "reference") return "reference at rtol " + fmt(p.rtol);
    if (p.method == "adaptive") return "adaptive at tolerance " + fmt(p.tolerance);
    return p.method + " at dt = " + fmt(p.dt) + " s";
}

// Evaluations against cost: the reference spends the fewest right-hand-side evaluations
// for an accuracy, but each of its evaluations carries the solver's work (error
// estimate, step and order control, event checks), so per evaluation it costs far more
// than an explicit step's force evaluation. "At every accuracy" is checked, not assumed:
// for each stable simulator point, is there a reference point at least as accurate with
// no more evaluations?
std::string evaluations_finding(const std::vector<WorkPoint>& pts, const WorkPoint& ref, const WorkPoint& rk4) {
    int sim_points = 0, beaten = 0;
    for (const WorkPoint& p : pts) {
        if (p.method == "reference" || !p.stable || !std::isfinite(p.evals)) continue;
        ++sim_points;
        for (const WorkPoint& r : pts)
            if (r.method == "reference" && r.ranked_error() <= p.ranked_error() && r.evals <= p.evals) {
                ++beaten;
                break;
            }
    }
    const double ref_per_eval = ref.t_min() / ref.evals, rk4_per_eval = rk4.t_min() / rk4.evals;
    const std::string lead = beaten == sim_points
                                 ? "The reference needs the fewest right-hand-side evaluations at every accuracy: "
                                 : "The reference does not always need the fewest right-hand-side evaluations: ";
    return lead + "for " + std::to_string(beaten) + " of " + std::to_string(sim_points) +
           " simulator points a reference tolerance is at least as accurate with no more evaluations; at rtol 1e-10 "
           "it uses " + fmt(ref.evals, 3) + " per particle per simulated second against " + fmt(rk4.evals, 3) +
           " for RK4's cheapest 1 mm point (dt = " + fmt(rk4.dt) + " s). Yet it costs " + times_text(ref.work / rk4.work) +
           "x RK4's counted work, because each of its evaluations carries the solver's work around it (the cost "
           "model prices a reference step at " + fmt(cost_model::reference_step, 4) + " wu and a right-hand side at " +
           fmt(cost_model::reference_rhs, 4) + " wu against " + fmt(cost_model::rhs_eval, 2) +
           " wu for a force evaluation) (measured: " +
           times_text(ref.t_min() / rk4.t_min()) + "x RK4's CPU time, " + fmt(ref_per_eval * 1e9, 3) +
           " ns per evaluation against " + fmt(rk4_per_eval * 1e9, 3) + " ns). The cost-evals plot shows the same "
           "runs against evaluations.";
}

void add_findings(StudySummary& s, const std::vector<WorkPoint>& pts, const std::vector<EffectRatio>& added,
                  const std::vector<EffectRatio>& absent, int particles) {
    const WorkPoint* best = cheapest_meeting(pts, "");
    const WorkPoint* book = cheapest_meeting(pts, "book");
    const WorkPoint* rk4 = cheapest_meeting(pts, "rk4");
    std::string book_text;
    if (book && best) {
        book_text = "; the book's scheme needs dt = " + fmt(book->dt) + " s and " + times_text(book->work / best->work) +
                    "x the work";
    } else {
        const WorkPoint* finest = nullptr;
        for (const WorkPoint& p : pts)
            if (p.method == "book" && p.stable && (!finest || p.dt < finest->dt)) finest = &p;
        const double w = extrapolated_work(pts, "book");
        book_text = "; the book's scheme does not reach it in the sweep (" + error_text(*finest) + " at dt = " +
                    fmt(finest->dt) + " s)" +
                    (best && std::isfinite(w) ? " and would need about " + times_text(w / best->work) +
                                                    "x that work by extrapolation"
                                              : "");
    }
    if (best)
        s.findings.push_back("Counted in the cost model's work units, the cheapest way to 1 mm on " +
                             std::to_string(particles) + " drag-fall particles is " + method_label(*best) + ": " +
                             fmt(best->work) + " wu per particle per simulated second (measured: " +
                             fmt(best->t_min() * 1e6) + " us of CPU), max error " + error_text(*best) + book_text + ".");
    const WorkPoint* r4 = find_point(pts, "rk4", ratio_dt);
    const WorkPoint* bk = find_point(pts, "book", ratio_dt);
    s.findings.push_back("At equal dt = 0.01 s an RK4 step is " + fmt(r4->work / bk->work, 3) +
                         "x the book's counted work (four force evaluations against one, on the same " +
                         fmt(cost_model::particle_step, 2) + " wu per particle-step), and its error is " +
                         error_text(*r4) + " against the book's " + error_text(*bk) + ". Measured CPU time puts "
                         "the ratio elsewhere (measured: " + fmt(r4->t_min() / bk->t_min(), 3) + "x): the model's "
                         "weights are fitted to the presets' runs, whose particle-steps carry contact tests, events "
                         "and sampling besides the forces (README, cost model).");
    int front = 0;
    std::string members;
    for (const WorkPoint& p : pts)
        if (p.pareto) {
            ++front;
            if (members.find(p.method) == std::string::npos) members += (members.empty() ? "" : ", ") + p.method;
        }
    s.findings.push_back(std::to_string(front) + " points form the Pareto front of error against counted work; they "
                         "come from " + members + ".");
    for (const WorkPoint& p : pts)
        if (p.method == "reference" && p.rtol == 1e-10 && rk4)
            s.findings.push_back(evaluations_finding(pts, p, *rk4));
    std::string effects;
    for (const EffectRatio& r : added) effects += (effects.empty() ? "" : ", ") + r.effect + " x" + fmt(r.ratio, 3);
    double worst = 0.0, gravity = nan_v;
    for (const EffectRatio& r : absent)
        if (r.effect != "gravity") worst = std::max(worst, r.ratio);
        else gravity = r.ratio;
    s.findings.push_back("On the book-code preset each effect multiplies the time per particle-step (measured: " +
                         effects + "). The plan drops an effect that the scene leaves out from the step, so it costs "
                         "nothing, not even the price of an effect kept at zero strength (zero wind, say); the time "
                         "without it over the time with it present but doing nothing shows it (measured: at most " +
                         fmt(worst, 3) + "x over drag, wind, ground and obstacles; gravity " + fmt(gravity, 3) +
                         "x, one constant addition per particle-step, within timing noise).");
}

std::string explanation(const std::vector<WorkPoint>& pts, const std::vector<EffectRatio>& added) {
    const WorkPoint* book = cheapest_meeting(pts, "book");
    const WorkPoint* rk4 = cheapest_meeting(pts, "rk4");
    double obstacles = nan_v;
    for (const EffectRatio& r : added)
        if (r.effect == "obstacles") obstacles = r.ratio;
    std::string s =
        "We ran every integrator at every time step on a few hundred falling particles with air drag, measured how "
        "far each ends up from an accurate reference, and plotted error against cost, counted (a fixed price per "
        "step, force evaluation and contact test, the same on any machine) and as measured CPU time: the lower "
        "left is better. An RK4 step makes four force evaluations where a simple step makes one, but its error "
        "falls so fast with dt that it reaches a millimetre with far larger steps";
    const double book_w = extrapolated_work(pts, "book");
    if (rk4 && book)
        s += " (dt = " + fmt(rk4->dt) + " s against " + fmt(book->dt) + " s for the book's scheme, " +
             times_text(book->work / rk4->work) + "x less work)";
    else if (rk4)
        s += " (dt = " + fmt(rk4->dt) + " s; the book's scheme does not get there even at the smallest step tried" +
             (std::isfinite(book_w) ? ", and would need about " + times_text(book_w / rk4->work) + "x RK4's work" : "") +
             ")";
    s += ". The fixed prices are fitted to the presets' runs (README, cost model), whose steps also test "
         "contacts, record events and write samples; a step of these bare scenes costs less than its price, so the "
         "measured time ratios between a simple scheme and RK4 or the reference differ from the counted ones (the "
         "measured CPU plot shows by how much). The reference solver is the most accurate but costs more per "
         "particle: use it to check, not to run a game. Effects cost time only when they are in the scene: an effect that is left out is not computed "
         "(measured: obstacles multiply the time of a step by " + fmt(obstacles, 2) + " in the book's scene).";
    return s;
}

void plot_all(const StudyContext& ctx, StudySummary& s, int particles, std::size_t preset_particles) {
    const std::string dir = ctx.out_dir + "/";
    auto csv = [&](const char* name) { return gp_string(dir + name); };
    // Columns of cost-work.csv: 7 evaluations, 8 counted work, 9 measured CPU time.
    for (const auto& [base, col] : {std::pair{"cost-work", "8"}, std::pair{"cost-evals", "7"},
                                    std::pair{"cost-cpu-measured", "9"}})
        study_files::plot(ctx, s, "cost-work.gp", base,
                          {{"data", csv("cost-work.csv")}, {"front", csv("cost-pareto.csv")}, {"xcol", col},
                           {"target", num(target_error)}, {"particles", std::to_string(particles)}});
    study_files::plot(ctx, s, "cost-bounce.gp", "cost-bounce",
                      {{"data", csv("cost-bounce.csv")}, {"target", num(target_error)}});
    study_files::plot(ctx, s, "cost-presets.gp", "cost-presets",
                      {{"data", csv("cost-presets.csv")}, {"particles", std::to_string(preset_particles)}});
    study_files::plot(ctx, s, "cost-effects.gp", "cost-effects-measured",
                      {{"effects", csv("cost-effects.csv")}, {"ratios", csv("cost-effect-ratios.csv")}});
}

}  // namespace

StudySummary run_cost_study(const StudyContext& ctx) {
    const Sizes z = sizes_for(ctx.quick);
    StudySummary s;
    const Scene base = work_scene(z, ctx.seed);
    const Plan<double> ref_plan = compile_plan<double>(base);
    const std::vector<double> times = uniform_sample_times(z.t_end, sample_dt);

    std::vector<SimConfig> configs = sim_configs(base, z);
    std::vector<EffectConfig> effects = effect_configs(z, ctx.seed);
    Progress progress("cost", 1 + long(configs.size()) * (1 + z.repeats) + long(reference_rtols.size()) * z.repeats +
                                  long(effects.size()) * z.repeats);

    Sweep& sweep = *ctx.sweep;
    // Every shard needs the yardstick: each run is compared with it.
    const Truth truth = sweep.map<Truth>(1, [&](std::size_t) { return truth_for(ref_plan, times); },
                                         Share::every_shard)[0];
    progress.tick();
    measure_sim_errors(configs, truth, z, sweep, progress);
    time_sim_configs(configs, z, sweep, progress);
    std::vector<WorkPoint> pts;
    for (SimConfig& c : configs) pts.push_back(std::move(c.point));
    configs.clear();
    for (WorkPoint& p : reference_points(ref_plan, times, truth, z, sweep, progress)) pts.push_back(std::move(p));

    const std::vector<BouncePoint> bounce = bounce_work_precision(ctx.quick, ctx.seed, sweep);
    const std::vector<PresetPoint> presets = preset_work_precision(ctx.quick, sweep);

    time_effects(effects, z, sweep, progress);
    if (sweep.partial()) return s;
    mark_pareto(pts);
    const std::vector<EffectRatio> added = effect_ratios(effects);
    const std::vector<EffectRatio> absent = absent_ratios(effects);

    {
        using study_files::open_table;
        write_work(open_table(ctx, s, "cost-work.csv").get(), pts);
        write_pareto(open_table(ctx, s, "cost-pareto.csv").get(), pts);
        write_effects(open_table(ctx, s, "cost-effects.csv").get(), effects);
        write_ratios(open_table(ctx, s, "cost-effect-ratios.csv").get(), added, absent);
        write_bounce_work(open_table(ctx, s, "cost-bounce.csv").get(), bounce);
        write_preset_work(open_table(ctx, s, "cost-presets.csv").get(), presets);
    }
    add_bounce_figures(s, bounce);
    add_preset_figures(s, presets);
    add_work_figures(s, pts, truth);
    add_effect_figures(s, added, absent);
    add_findings(s, pts, added, absent, z.particles);
    s.findings.push_back(
        "Through impacts (drops with drag onto the ground, e = 0.6) only split contacts keep the integrators' order: "
        "in counted work the cheapest way to 1 mm is " +
        s.extra.value("bounce_cheapest_1mm", std::string("none in the sweep")) +
        "; semi-implicit Euler with swept contacts, at its most accurate dt in the sweep (error " +
        fmt(s.extra.value("bounce_symplectic_swept_best_error_m", nan_v)) + " m), costs " +
        s.text("bounce_work_ratio_symplectic_swept_best_vs_rk4_split") +
        "x the work of RK4 with split contacts at least as accurate (measured: " +
        s.text("bounce_time_ratio_symplectic_swept_best_vs_rk4_split_measured_ratio") + "x its CPU time).");
    const std::size_t preset_particles = presets.empty() ? 0 : presets.front().particles;
    s.findings.push_back(
        "On the presets (their first particles over 30 s, double, against the reference that solves the same "
        "contact law): in counted work, the cheapest way to 1 m on book-code is " +
        s.extra.value("preset_cheapest_1m_book_code", std::string("none in the sweep")) + " and to 0.1 m " +
        s.extra.value("preset_cheapest_0p1m_book_code", std::string("none in the sweep")) + "; on book-text " +
        s.extra.value("preset_cheapest_1m_book_text", std::string("none in the sweep")) + " and " +
        s.extra.value("preset_cheapest_0p1m_book_text", std::string("none in the sweep")) +
        ". The smallest error with split contacts is " + s.text("preset_best_error_split_book_code") +
        " m on book-code and " + s.text("preset_best_error_split_book_text") + " m on book-text (swept: " +
        s.text("preset_best_error_swept_book_code") + " m and " + s.text("preset_best_error_swept_book_text") + " m).");
    s.explanation = explanation(pts, added);
    s.extra["timing"] = "Decisions (the cheapest points, the Pareto front, ratios at equal accuracy) on counted work "
                        "in the cost model (README). Measured CPU time of the running thread (CLOCK_THREAD_CPUTIME_ID) "
                        "around the stepping loop only, each measurement the mean of as many runs as fill " +
                        fmt(z.min_seconds) + " s, repeated " + std::to_string(z.repeats) + " times interleaved; the "
                        "CPU plot uses the minimum, the tables give the median too. The reference is timed by its own "
                        "per-thread CPU clock.";
    s.extra["setup"] = std::to_string(z.particles) + " particles m = 1 kg, r = 0.1 m, velocities uniform in [-20, 20]^2 "
                       "m/s (seed " + std::to_string(ctx.seed) + "), gravity + drag, t_end " + fmt(z.t_end) +
                       " s, samples every 0.1 s; reference CVODE Adams, atol = rtol; effects on the book-code preset, "
                       + std::to_string(z.effect_steps) + " steps of 0.1 s";
    plot_all(ctx, s, z.particles, preset_particles);
    return s;
}

}  // namespace eulerlab
