#include "studies/tune.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>
#include <ctime>

#include "reference/compare.h"
#include "sim/plan.h"
#include "sim/run.h"
#include "studies/archive_types.h"
#include "studies/progress.h"
#include "studies/study_geometry.h"
#include "studies/sweep.h"

namespace eulerlab {

template <class A>
void fields(A& a, RunWork& w) { a(w.particle_steps, w.rhs_evals, w.contact_tests, w.integrator, w.collisions); }

template <class A>
void fields(A& a, TuneCandidate& c) {
    a(c.divisor, c.dt, c.smallest, c.stable, c.instability, c.step_length, c.missed_share, c.tunnel_safe, c.abandoned,
      c.t_reached, c.max_position_error, c.rms_position_error, c.work, c.cost, c.cpu_measured, c.timed_runs);
}

template <class A>
void fields(A& a, TuneConfig& c) { a(c.integrator, c.collisions, c.response, c.scalar, c.candidates, c.pilot, c.stop); }

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::string fmt(const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

std::string g3(double v) { return std::isfinite(v) ? fmt("%.3g", v) : std::string(v > 0 ? "inf" : "nan"); }

}  // namespace

Scene with_first_particles(const Scene& scene, std::size_t n) {
    const Layout layout = make_layout(scene);
    Scene s = scene;
    s.particles.reset();
    s.particle.clear();
    for (std::size_t i = 0; i < n && i < layout.particle_position.size(); ++i)
        s.particle.push_back({layout.particle_position[i], layout.particle_velocity[i], layout.particle_mass[i],
                              layout.particle_radius[i]});
    s.obstacles.reset();
    s.obstacle.clear();
    for (std::size_t k = 0; k < layout.obstacle_center.size(); ++k)
        s.obstacle.push_back({layout.obstacle_center[k], layout.obstacle_radius[k], layout.obstacle_mass[k],
                              layout.obstacle_restitution[k], layout.obstacle_tolerance[k]});
    return s;
}

namespace {

std::size_t particles_in(const Scene& scene) {
    return scene.particle.size() + (scene.particles ? std::size_t(std::max(0, scene.particles->count)) : 0);
}

std::size_t particles_to_tune(const Scene& scene, const TuneOptions& opt) {
    const std::size_t all = particles_in(scene);
    if (opt.particles > 0) return std::min<std::size_t>(all, std::size_t(opt.particles));
    return std::min<std::size_t>(all, std::size_t(std::max(1, opt.auto_particle_limit)));
}

// ------------------------------------------------------------------------------------
// The reference run and what the criteria take from it.

struct ReferenceRun {
    Trajectory trajectory;
    double error = 0.0;   // m
    ReferenceStats stats;
    double max_speed = 0.0;
};

double max_speed_of(const Trajectory& tr) {
    double v = 0.0;
    for (const State<double>& s : tr.samples)
        for (std::size_t i = 0; i < s.size(); ++i) v = std::max(v, std::hypot(s.vx[i], s.vy[i]));
    // Impact speeds: the fastest moment of a bounce can fall between two samples.
    for (const ImpactEvent& e : tr.events)
        if (e.kind != EventKind::wrap) v = std::max(v, std::fabs(e.vn_in));
    return v;
}

template <class A>
void fields(A& a, ReferenceRun& r) { a(r.trajectory, r.error, r.stats, r.max_speed); }

ReferenceRun run_reference(const Scene& scene, const TuneOptions& opt) {
    const Plan<double> plan = compile_plan<double>(scene);
    const std::vector<double> times = uniform_sample_times(scene.run.t_end, scene.run.dt);
    ReferenceResult first = integrate_reference(plan, times, opt.reference);
    const ReferenceErrorEstimate est = reference_error_estimate(plan, times, opt.reference, first);
    ReferenceRun r;
    r.error = est.max_position_error;
    r.stats = first.stats;
    r.max_speed = max_speed_of(first.trajectory);
    r.trajectory = std::move(first.trajectory);
    return r;
}

// Shortest head-on chord half the discrete rule can see: R + r + tol, the smallest over
// every particle and obstacle (inf without obstacles).
double detection_length_of(const Scene& scene) {
    const Plan<double> plan = compile_plan<double>(scene);
    double r_min = inf, reach = inf;
    for (double r : plan.props.radius) r_min = std::min(r_min, r);
    for (std::size_t k = 0; k < plan.obstacles.size(); ++k)
        reach = std::min(reach, plan.obstacles.radius[k] + plan.obstacles.tolerance[k]);
    return plan.obstacles.size() > 0 ? reach + r_min : inf;
}

// (R + r, R + r + tol) of every obstacle with the smallest particle: the pairs the
// missed share of criterion (b) is the worst over.
std::vector<std::pair<double, double>> reaches_of(const Scene& scene) {
    const Plan<double> plan = compile_plan<double>(scene);
    double r_min = inf;
    for (double r : plan.props.radius) r_min = std::min(r_min, r);
    std::vector<std::pair<double, double>> out;
    for (std::size_t k = 0; k < plan.obstacles.size(); ++k) {
        const double reach = plan.obstacles.radius[k] + r_min;
        out.emplace_back(reach, reach + plan.obstacles.tolerance[k]);
    }
    return out;
}

double missed_share_of(const TuneSweep& sw, double step_length) {
    double worst = 0.0;
    for (const auto& [reach, reach_tol] : sw.reaches)
        worst = std::max(worst, geometry::beam_tunnel_fraction(reach, reach_tol, step_length));
    return worst;
}

// The longest step length whose missed share is at most sw.miss for every obstacle.
double max_step_length_of(const TuneSweep& sw) {
    double best = inf;
    for (const auto& [reach, reach_tol] : sw.reaches)
        best = std::min(best, geometry::step_length_for_beam_fraction(reach, reach_tol, sw.miss));
    return best;
}

void judge_tunnelling(const TuneSweep& sw, const TuneConfig& c, TuneCandidate& cand) {
    cand.missed_share = c.collisions != CollisionMode::discrete ? 0.0 : missed_share_of(sw, cand.step_length);
    cand.tunnel_safe = cand.missed_share <= sw.miss;
}

// ------------------------------------------------------------------------------------
// Configurations and candidates.

std::vector<TuneConfig> configurations(const TuneOptions& opt, const std::vector<ScalarKind>& scalars,
                                       bool contacts) {
    std::vector<TuneConfig> out;
    // The book's scheme in its extra arithmetics first: it is then the row read as "the
    // book's own scheme".
    for (ScalarKind x : opt.book_scalars)
        if (std::find(scalars.begin(), scalars.end(), x) == scalars.end())
            out.push_back({IntegratorKind::book, CollisionMode::discrete, ResponseMode::force, x, {}, {}, TuneStop::ladder_end});
    for (ScalarKind x : scalars) {
        for (IntegratorKind k : opt.integrators) {
            // The book's scheme is its one-step impact force; the others take the impulse
            // (the velocity jumps at once), which the swept test needs too.
            const ResponseMode resp = k == IntegratorKind::book ? ResponseMode::force : ResponseMode::impulse;
            out.push_back({k, CollisionMode::discrete, resp, x, {}, {}, TuneStop::ladder_end});
        }
        if (!contacts) continue;
        for (CollisionMode mode : {CollisionMode::swept, CollisionMode::split}) {
            if (!(mode == CollisionMode::swept ? opt.swept : opt.split)) continue;
            for (IntegratorKind k : opt.integrators)
                if (k != IntegratorKind::book) out.push_back({k, mode, ResponseMode::impulse, x, {}, {}, TuneStop::ladder_end});
        }
    }
    return out;
}

Scene candidate_scene(const Scene& base, const TuneConfig& c, double dt) {
    Scene s = base;
    s.run.integrator = c.integrator;
    s.run.collisions = c.collisions;
    s.run.response = c.response;
    s.run.scalar = c.scalar;
    s.run.dt = dt;
    return s;
}

// One run of the candidate: its trajectory at the output spacing (when asked), its
// counted work and its measured CPU. `keep_going` bounds the work inside the run.
template <class T>
RunOutcome simulate(const Scene& scene, long long every, Trajectory* out,
                    const std::function<bool(long long, long long)>& keep_going) {
    const Plan<T> plan = compile_plan<T>(scene);
    RunOptions ro;
    ro.steps_per_sample = every;
    ro.keep_going = keep_going;
    return run_simulation<T>(plan, ro, out ? collect_into<T>(*out) : SampleSink<T>([](double, const State<T>&) {}));
}

double thread_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// The measured CPU is this thread's, around the whole run: the process clock the run
// reports would also count the other runs of a parallel sweep.
RunOutcome simulate(const Scene& scene, long long every, Trajectory* out,
                    const std::function<bool(long long, long long)>& keep_going = {}) {
    const double c0 = thread_cpu_seconds();
    RunOutcome r = stored_as_float(scene.run.scalar) ? simulate<float>(scene, every, out, keep_going)
                                                     : simulate<double>(scene, every, out, keep_going);
    r.cpu_seconds = thread_cpu_seconds() - c0;
    return r;
}

std::string describe(const Instability& u) {
    char b[512];
    std::snprintf(b, sizeof b, "particle %zu at t = %.4g s (%s)", u.id, u.t, u.cause.c_str());
    return b;
}

std::size_t surfaces_of(const Scene& s) { return s.obstacle.size() + (s.ground ? 1 : 0); }

double particle_seconds(const Scene& s, double t) { return double(particles_in(s)) * t; }

// Per particle per simulated second over the first t seconds.
double cost_of(const RunWork& w, const Scene& s, double t) { return work_units(w) / particle_seconds(s, t); }

RunWork work_of(const Scene& s, long long steps, long long substeps) {
    return run_work(s.run.integrator, s.run.collisions, particles_in(s), surfaces_of(s), steps, substeps);
}

// The work of these integrators per outer step is fixed, so a run's work is known before it runs.
bool fixed_work(IntegratorKind k) { return k != IntegratorKind::substep && k != IntegratorKind::adaptive; }

TuneCandidate measure(const Scene& base, const TuneConfig& c, int k, const ReferenceRun& ref, const TuneSweep& sw) {
    TuneCandidate cand;
    cand.divisor = k;
    cand.dt = base.run.dt / double(k);
    cand.step_length = ref.max_speed * cand.dt;
    judge_tunnelling(sw, c, cand);
    cand.max_position_error = cand.rms_position_error = inf;
    const Scene s = candidate_scene(base, c, cand.dt);
    const long long steps = *step_count(s.run.t_end, s.run.dt);
    const double budget = sw.max_cost * particle_seconds(s, s.run.t_end);  // wu for the run
    if (fixed_work(c.integrator)) {
        const RunWork whole = work_of(s, steps, 0);
        if (work_units(whole) > budget) {
            // Not run: the step at which the budget would be spent.
            cand.abandoned = true;
            cand.work = whole;
            cand.cost = cost_of(whole, s, s.run.t_end);
            const double per_step = work_units(work_of(s, 1, 0));
            cand.t_reached = step_time(static_cast<long long>(budget / per_step), s.run.dt);
            return cand;
        }
    }
    long long stopped_steps = 0, stopped_substeps = 0;
    auto keep_going = [&](long long n, long long sub) {
        if (work_units(work_of(s, n, sub)) <= budget) return true;
        stopped_steps = n;
        stopped_substeps = sub;
        return false;
    };
    Trajectory tr;
    const RunOutcome r = fixed_work(c.integrator) ? simulate(s, k, &tr) : simulate(s, k, &tr, keep_going);
    cand.timed_runs = 1;
    if (r.stopped) {
        cand.abandoned = true;
        cand.t_reached = step_time(stopped_steps, s.run.dt);
        cand.work = work_of(s, stopped_steps, stopped_substeps);
        // A lower bound: the run had not finished.
        cand.cost = cost_of(cand.work, s, cand.t_reached);
        cand.cpu_measured = r.cpu_seconds / particle_seconds(s, cand.t_reached);
        return cand;
    }
    cand.work = work_of(s, r.steps, r.substeps);
    cand.t_reached = r.instability ? r.instability->t : s.run.t_end;
    cand.cost = cost_of(cand.work, s, s.run.t_end);
    cand.cpu_measured = r.cpu_seconds / particle_seconds(s, s.run.t_end);
    if (r.instability) {
        cand.stable = false;
        cand.instability = describe(*r.instability);
        return cand;
    }
    const TrajectoryError e = compare_trajectories(tr, ref.trajectory, s.world);
    cand.max_position_error = e.max_position_error;
    cand.rms_position_error = e.rms_position_error;
    return cand;
}

// More timed runs of a candidate that answers some tolerance, for its measured CPU: the
// minimum (the run least disturbed by the rest of the machine). Reported, not decided on.
void time_again(const Scene& base, const TuneConfig& c, TuneCandidate& cand, int repetitions) {
    const Scene s = candidate_scene(base, c, cand.dt);
    for (; cand.timed_runs < repetitions; ++cand.timed_runs)
        cand.cpu_measured =
            std::min(cand.cpu_measured, simulate(s, cand.divisor, nullptr).cpu_seconds / particle_seconds(s, s.run.t_end));
}
// The rms error has stopped falling: no better than ratio x the best at span x dt or more.
bool on_plateau(const std::vector<TuneCandidate>& cands, double ratio, double span) {
    const TuneCandidate& last = cands.back();
    double best_coarse = inf;
    for (const TuneCandidate& c : cands)
        if (c.dt >= span * last.dt * (1.0 - 1e-9)) best_coarse = std::min(best_coarse, c.rms_position_error);
    return std::isfinite(best_coarse) && std::isfinite(last.rms_position_error) &&
           last.rms_position_error > ratio * best_coarse;
}

std::optional<TuneStop> stop_after(const TuneConfig& c, double tightest, const TuneOptions& opt) {
    const TuneCandidate& last = c.candidates.back();
    if (last.abandoned) return TuneStop::cost;
    const std::size_t n = c.candidates.size();
    if (n >= 2 && c.passes_at(n - 2, tightest, opt.confirm))
        return opt.whole_ladder ? std::nullopt : std::optional(TuneStop::passed);
    if (!opt.confirm && last.passes(tightest))
        return opt.whole_ladder ? std::nullopt : std::optional(TuneStop::passed);
    if (!opt.whole_ladder && !last.passes(tightest) && on_plateau(c.candidates, opt.plateau_ratio, opt.plateau_span))
        return TuneStop::plateau;
    return std::nullopt;
}

// The candidates that answer a tolerance for the first time get their repeated timing.
void time_answers(const Scene& base, TuneConfig& c, const std::vector<double>& tolerances,
                  std::vector<bool>& answered, const TuneOptions& opt) {
    for (std::size_t t = 0; t < tolerances.size(); ++t) {
        if (answered[t]) continue;
        for (std::size_t j = 0; j < c.candidates.size(); ++j) {
            if (!c.passes_at(j, tolerances[t], opt.confirm)) continue;
            answered[t] = true;
            time_again(base, c, c.candidates[j], opt.repetitions);
            break;
        }
    }
}

// The pilot's run at divisor k when it made one (the same run), else a new one.
TuneCandidate measure_or_reuse(const Scene& base, const TuneConfig& c, int k, const ReferenceRun& ref,
                               const TuneSweep& sw) {
    for (const TuneCandidate& p : c.pilot)
        if (p.divisor == k) return p;
    return measure(base, c, k, ref, sw);
}

// The pilot runs of one configuration (TuneOptions::pilot_divisors).
std::vector<TuneCandidate> pilot_of(const Scene& base, const TuneConfig& c, const ReferenceRun& ref,
                                    const TuneSweep& sw, const TuneOptions& opt) {
    std::vector<TuneCandidate> out;
    for (int k : opt.pilot_divisors) out.push_back(measure(base, c, k, ref, sw));
    return out;
}

// The timestep budget: the two closed-form limits and the pilot of each configuration.
TimestepBudget budget_of(const Scene& base, const std::vector<TuneConfig>& configs, const TuneSweep& sw,
                         const TuneOptions& opt) {
    TimestepBudget b;
    b.tolerances = opt.budget_tolerances;
    b.max_speed = sw.max_speed;
    b.miss = sw.miss;
    for (int k : opt.pilot_divisors) b.pilot_dt.push_back(base.run.dt / double(k));
    const Plan<double> plan = compile_plan<double>(base);
    const double tunnel_dt = sw.max_speed > 0.0 ? sw.max_step_length / sw.max_speed : inf;
    for (const TuneConfig& c : configs) {
        std::vector<std::pair<double, double>> points;
        for (const TuneCandidate& p : c.pilot) points.emplace_back(p.dt, p.max_position_error);
        b.lines.push_back(budget_line(c.integrator, c.collisions, c.scalar, stability_dt(plan, c.integrator, sw.max_speed),
                                      c.collisions == CollisionMode::discrete ? tunnel_dt : inf, points,
                                      b.tolerances));
    }
    return b;
}

void sweep_config(const Scene& base, TuneConfig& c, const std::vector<double>& tolerances, const TuneOptions& opt,
                  const ReferenceRun& ref, const TuneSweep& sw, Progress& progress) {
    std::vector<bool> answered(tolerances.size(), false);
    const double tightest = *std::min_element(tolerances.begin(), tolerances.end());
    std::vector<int> ks = opt.divisors;
    std::sort(ks.begin(), ks.end());
    c.stop = TuneStop::ladder_end;
    for (std::size_t j = 0; j < ks.size(); ++j) {
        c.candidates.push_back(measure_or_reuse(base, c, ks[j], ref, sw));
        c.candidates.back().smallest = j + 1 == ks.size();
        progress.tick();
        time_answers(base, c, tolerances, answered, opt);
        if (const std::optional<TuneStop> stop = stop_after(c, tightest, opt)) {
            c.stop = *stop;
            progress.tick(static_cast<long long>(ks.size() - j - 1));
            return;
        }
    }
    for (std::size_t j = 0; j < c.candidates.size(); ++j)
        if (c.passes_at(j, tightest, opt.confirm)) c.stop = TuneStop::passed;
}

void check_options(const std::vector<double>& tolerances, const TuneOptions& opt) {
    if (tolerances.empty()) throw TuneRefused("tune: no tolerance given");
    for (double t : tolerances)
        if (!(t > 0.0) || !std::isfinite(t)) throw TuneRefused("tune: the tolerance must be a positive number of metres");
    if (opt.divisors.empty()) throw TuneRefused("tune: no candidate dt");
    for (int k : opt.pilot_divisors)
        if (k < 1) throw TuneRefused("tune: pilot divisors must be >= 1");
    for (int k : opt.divisors)
        if (k < 1) throw TuneRefused("tune: candidate divisors must be >= 1");
    if (opt.integrators.empty()) throw TuneRefused("tune: no integrator to try");
}

void refuse_below_resolution(const TuneSweep& s, double tightest) {
    if (tightest >= s.min_tolerance) return;
    char b[512];
    std::snprintf(b, sizeof b,
                  "tolerance %.3g m is below what the reference resolves: its error estimate is %.3g m (rtol %.0e "
                  "against rtol %.0e), and a tolerance must be at least 10x that, %.3g m",
                  tightest, s.reference_error, s.reference_rtol, std::max(s.reference_rtol / 100.0, 1e-14),
                  s.min_tolerance);
    throw TuneRefused(b);
}

}  // namespace

bool TuneConfig::passes_at(std::size_t j, double tolerance, bool confirm) const {
    if (j >= candidates.size() || !candidates[j].passes(tolerance)) return false;
    if (!confirm || candidates[j].smallest) return true;
    return j + 1 < candidates.size() && candidates[j + 1].passes(tolerance);
}

std::string TuneConfig::label() const {
    std::string l = to_string(integrator);
    if (collisions != CollisionMode::discrete) l += std::string("/") + to_string(collisions);
    return l + "/" + to_string(scalar);
}

namespace {

// What a sweep knows of its scene before any run; `base` is the scene as tuned.
TuneSweep sweep_setup(const Scene& scene, const TuneOptions& opt, Scene& base) {
    TuneSweep sw;
    sw.scene = scene.source;
    sw.particles_in_scene = particles_in(scene);
    sw.particles = particles_to_tune(scene, opt);
    base = with_first_particles(scene, sw.particles);
    if (opt.t_end > 0.0) base.run.t_end = opt.t_end;
    if (!step_count(base.run.t_end, base.run.dt))
        throw TuneRefused("tune: t_end " + g3(base.run.t_end) + " s is not a whole number of steps of " +
                          g3(base.run.dt) + " s");
    sw.t_end = base.run.t_end;
    sw.spacing = base.run.dt;
    sw.scalars = opt.scalars.empty() ? std::vector<ScalarKind>{base.run.scalar} : opt.scalars;
    sw.obstacles = base.obstacle.size();
    sw.has_contacts = base.ground.has_value() || !base.obstacle.empty();
    sw.reference_rtol = opt.reference.rtol;
    return sw;
}

// The criteria and the configurations, once the reference is known.
void sweep_criteria(TuneSweep& sw, const Scene& base, const ReferenceRun& ref, double tightest,
                    const TuneOptions& opt) {
    sw.reference_error = ref.error;
    const double reference_particle_seconds = double(sw.particles) * sw.t_end;
    sw.reference_stats = ref.stats;
    sw.reference_cost = work_units(ref.stats) / reference_particle_seconds;
    sw.reference_cpu_measured = ref.stats.cpu_seconds / reference_particle_seconds;
    sw.max_speed = ref.max_speed;
    sw.min_tolerance = opt.refuse_factor * ref.error;
    refuse_below_resolution(sw, tightest);
    sw.detection_length = detection_length_of(base);
    sw.miss = opt.miss;
    sw.reaches = reaches_of(base);
    sw.max_step_length = max_step_length_of(sw);
    sw.max_cost_factor = opt.max_cost_factor;
    sw.confirm = opt.confirm;
    sw.plateau_ratio = opt.plateau_ratio;
    sw.plateau_span = opt.plateau_span;
    sw.max_cost = opt.max_cost_factor * sw.reference_cost;
    sw.configs = configurations(opt, sw.scalars, sw.has_contacts);
}

// Configuration c of scene s, one item of the sweeps over every scene's configurations.
struct TuneItem {
    std::size_t scene = 0, config = 0;
};

// The order to start the ladders in, the heaviest first, so that no long ladder is left
// running alone at the end: by the counted work of the configuration's pilot runs (a
// ladder's work grows with its pilot's). Only a schedule: the results do not depend on it.
std::vector<std::size_t> heaviest_first(const std::vector<std::vector<TuneCandidate>>& pilots) {
    std::vector<double> work(pilots.size(), 0.0);
    for (std::size_t i = 0; i < pilots.size(); ++i)
        for (const TuneCandidate& p : pilots[i])
            if (p.timed_runs > 0) work[i] += work_units(p.work);  // run (not abandoned before it ran)
    std::vector<std::size_t> order(pilots.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return work[a] > work[b]; });
    return order;
}

}  // namespace

std::vector<TuneSweep> sweep_scenes(const std::vector<Scene>& scenes, const std::vector<double>& tolerances,
                                    const TuneOptions& opt) {
    check_options(tolerances, opt);
    const double tightest = *std::min_element(tolerances.begin(), tolerances.end());
    std::vector<TuneSweep> sws;
    std::vector<Scene> bases(scenes.size());
    for (std::size_t s = 0; s < scenes.size(); ++s) sws.push_back(sweep_setup(scenes[s], opt, bases[s]));

    Sweep here;
    Sweep& runs = opt.sweep ? *opt.sweep : here;
    // Every shard needs the references: each run is compared with its scene's.
    const std::vector<ReferenceRun> refs = runs.map<ReferenceRun>(
        scenes.size(), [&](std::size_t s) { return run_reference(bases[s], opt); }, Share::every_shard);
    std::vector<TuneItem> items;
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        sweep_criteria(sws[s], bases[s], refs[s], tightest, opt);
        for (std::size_t c = 0; c < sws[s].configs.size(); ++c) items.push_back({s, c});
    }
    // The configurations of every scene are independent of each other: item i of both
    // sweeps below is the same configuration, so a shard holds the pilot its ladder reuses.
    const std::vector<std::vector<TuneCandidate>> pilots =
        runs.map<std::vector<TuneCandidate>>(items.size(), [&](std::size_t i) {
            const TuneItem& it = items[i];
            return pilot_of(bases[it.scene], sws[it.scene].configs[it.config], refs[it.scene], sws[it.scene], opt);
        });
    for (std::size_t i = 0; i < items.size(); ++i) sws[items[i].scene].configs[items[i].config].pilot = pilots[i];
    if (!runs.partial()) {
        for (std::size_t s = 0; s < scenes.size(); ++s) {
            sws[s].budget = budget_of(bases[s], sws[s].configs, sws[s], opt);
            if (opt.on_budget) opt.on_budget(sws[s]);
        }
    }
    std::string label = "tune";
    for (const Scene& sc : scenes) label += " " + sc.source;
    Progress progress(label, static_cast<long long>(items.size() * opt.divisors.size()));
    const std::vector<TuneConfig> swept = runs.map<TuneConfig>(
        items.size(),
        [&](std::size_t i) {
            const TuneItem& it = items[i];
            TuneConfig c = sws[it.scene].configs[it.config];
            sweep_config(bases[it.scene], c, tolerances, opt, refs[it.scene], sws[it.scene], progress);
            return c;
        },
        Share::split, heaviest_first(pilots));
    for (std::size_t i = 0; i < items.size(); ++i) sws[items[i].scene].configs[items[i].config] = swept[i];
    return sws;
}

TuneSweep sweep_scene(const Scene& scene, const std::vector<double>& tolerances, const TuneOptions& opt) {
    return std::move(sweep_scenes({scene}, tolerances, opt).front());
}

// ------------------------------------------------------------------------------------
// Reading the answer.

namespace {

std::string failed_criteria(const TuneCandidate& c, double tolerance) {
    std::string s;
    auto add = [&](const char* w) { s += (s.empty() ? "" : "+") + std::string(w); };
    if (c.abandoned) add("work budget");
    if (!c.stable) add("stability");
    if (!c.tunnel_safe) add("tunnelling");
    if (!c.abandoned && c.stable && c.max_position_error > tolerance) add("accuracy");
    return s;
}

// Why nothing passed: how the search of the configuration ended.
std::string nothing_passes(const TuneConfig& c, double tolerance, double max_cost_factor) {
    const TuneCandidate& last = c.candidates.back();
    switch (c.stop) {
        case TuneStop::plateau: return "none: error floor from dt = " + g3(last.dt) + " s";
        case TuneStop::cost:
            return "none: over the work budget (" + g3(max_cost_factor) + "x the reference) at dt = " + g3(last.dt) + " s";
        default: return "none down to dt = " + g3(last.dt) + " s (" + failed_criteria(last, tolerance) + ")";
    }
}

TuneRow evaluate_config(const TuneConfig& c, std::size_t index, double tolerance, double max_cost_factor,
                        bool confirm) {
    TuneRow row;
    row.config = index;
    for (std::size_t j = 0; j < c.candidates.size(); ++j) {
        if (c.candidates[j].max_position_error < c.candidates[row.best].max_position_error) row.best = j;
        if (!row.passing && c.passes_at(j, tolerance, confirm)) row.passing = j;
    }
    if (!row.passing) row.limited_by = nothing_passes(c, tolerance, max_cost_factor);
    else if (*row.passing == 0) row.limited_by = "output spacing";
    else row.limited_by = failed_criteria(c.candidates[*row.passing - 1], tolerance);
    return row;
}

const TuneCandidate& chosen(const TuneResult& r, const TuneRow& row) {
    return r.sweep.configs[row.config].candidates[*row.passing];
}

const TuneCandidate& best_of(const TuneResult& r, const TuneRow& row) {
    return r.sweep.configs[row.config].candidates[row.best];
}

std::string cost_text(double c) { return g3(c) + " wu"; }

std::string cpu_text(double c) { return std::isfinite(c) ? g3(c * 1e6) + " us" : std::string("-"); }

// Why candidate j, which has the smallest error of its configuration, does not pass.
std::string why_not(const TuneConfig& cfg, std::size_t j, double tolerance, bool confirm) {
    const TuneCandidate& c = cfg.candidates[j];
    if (!c.passes(tolerance)) return "it fails on " + failed_criteria(c, tolerance);
    if (!confirm || j + 1 >= cfg.candidates.size())
        return "the search stopped before a smaller dt could confirm it";
    const TuneCandidate& next = cfg.candidates[j + 1];
    return "it is not confirmed: the next smaller dt, " + g3(next.dt) + " s, fails on " +
           failed_criteria(next, tolerance) +
           (next.abandoned || !next.stable ? "" : " (error " + g3(next.max_position_error) + " m)");
}

std::string configuration_text(const TuneResult& r, const TuneRow& row, const TuneCandidate& c) {
    const TuneConfig& cfg = r.sweep.configs[row.config];
    return std::string(to_string(cfg.integrator)) + " at dt = " + g3(c.dt) + " s with " + to_string(cfg.collisions) +
           " collisions (" + to_string(cfg.response) + " response, " + to_string(cfg.scalar) + ")";
}

std::string summary_of(const TuneResult& r) {
    if (r.recommended) {
        const TuneRow& row = r.rows[*r.recommended];
        const TuneCandidate& c = chosen(r, row);
        std::string s = "recommended: " + configuration_text(r, row, c) + ": max error " + g3(c.max_position_error) +
                        " m <= " + g3(r.tolerance) + " m, work " + cost_text(c.cost) +
                        " per particle per simulated second (" + g3(c.cost / r.sweep.reference_cost) +
                        "x the reference's)";
        if (r.sweep.confirm && c.smallest) s += " (the smallest candidate dt: no smaller one confirms it)";
        if (r.book && r.rows[*r.book].passing && *r.book != *r.recommended)
            s += ", " + g3(chosen(r, r.rows[*r.book]).cost / c.cost) + "x cheaper than the book's scheme at its own "
                 "passing dt of " + g3(chosen(r, r.rows[*r.book]).dt) + " s";
        return s;
    }
    const TuneRow& row = r.rows[r.best];
    const TuneCandidate& c = best_of(r, row);
    if (!std::isfinite(c.max_position_error))
        return "no configuration passes at " + g3(r.tolerance) + " m: none finished stable within the work budget";
    return "no configuration passes at " + g3(r.tolerance) + " m (stable, tunnel-safe, within the work budget, "
           "confirmed by the next smaller dt); the smallest error measured is " + g3(c.max_position_error) +
           " m, by " + configuration_text(r, row, c) + ", and " +
           why_not(r.sweep.configs[row.config], row.best, r.tolerance, r.sweep.confirm) + " (work " +
           cost_text(c.cost) + " per particle per simulated second)";
}

}  // namespace

TuneResult evaluate_sweep(const TuneSweep& sweep, double tolerance) {
    TuneResult r;
    r.sweep = sweep;
    r.tolerance = tolerance;
    for (std::size_t i = 0; i < sweep.configs.size(); ++i) {
        r.rows.push_back(evaluate_config(sweep.configs[i], i, tolerance, sweep.max_cost_factor, sweep.confirm));
        const TuneRow& row = r.rows.back();
        if (sweep.configs[i].integrator == IntegratorKind::book && !r.book) r.book = i;
        if (row.passing && (!r.recommended || chosen(r, row).cost < chosen(r, r.rows[*r.recommended]).cost))
            r.recommended = i;
        if (best_of(r, row).max_position_error < best_of(r, r.rows[r.best]).max_position_error) r.best = i;
    }
    r.summary = summary_of(r);
    return r;
}

TuneResult tune_scene(const Scene& scene, double tolerance_m, const TuneOptions& opt) {
    return evaluate_sweep(sweep_scene(scene, {tolerance_m}, opt), tolerance_m);
}

// ------------------------------------------------------------------------------------
// Presentation.

std::string criterion_text(const TuneSweep& s) {
    std::string t = "(a) stable: no particle non-finite or beyond 1e12 m / 1e9 m/s over the run; ";
    if (std::isfinite(s.max_step_length))
        t += "(b) discrete collisions miss at most " + g3(100.0 * s.miss) +
             " % of passes spread uniformly over the impact parameter, for every obstacle at v_max = " +
             g3(s.max_speed) + " m/s (fastest sample or impact of the reference run): v_max dt <= " +
             g3(s.max_step_length) + " m (head-on alone would allow " + g3(s.detection_length) +
             " m, which misses 21 % of such passes), i.e. dt <= " + g3(s.max_step_length / s.max_speed) +
             " s; void for swept and split collisions; ";
    else
        t += "(b) tunnelling: void (no obstacles; the ground is a half-plane test that nothing passes); ";
    t += "(c) max position error over all particles and samples (every " + g3(s.spacing) +
         " s) against the reference <= tolerance";
    return t;
}

namespace {

struct Cells {
    std::vector<std::string> cols;
};

// Measured columns end in "(measured)" (README, "Output files"): everything else is
// counted and comes out the same on every run.
const std::vector<std::string> header{"configuration", "largest passing dt", "limited by", "max error",
                                      "work/(particle*s)", "CPU/(particle*s) (measured)", "timed runs"};

Cells cells_of(const TuneResult& r, const TuneRow& row) {
    const TuneConfig& cfg = r.sweep.configs[row.config];
    const std::string name = cfg.label() + (cfg.response == ResponseMode::force ? " (force)" : "");
    if (row.passing) {
        const TuneCandidate& c = chosen(r, row);
        // The smallest candidate has no smaller one to confirm it.
        const std::string mark = r.sweep.confirm && c.smallest ? " *" : "";
        return {{name, g3(c.dt) + " s" + mark, row.limited_by, g3(c.max_position_error) + " m", cost_text(c.cost),
                 cpu_text(c.cpu_measured), std::to_string(c.timed_runs)}};
    }
    const TuneCandidate& b = best_of(r, row);
    if (!std::isfinite(b.max_position_error))  // no candidate finished (unstable or over budget)
        return {{name, "-", row.limited_by, "-", ">= " + cost_text(b.cost), cpu_text(b.cpu_measured),
                 std::to_string(b.timed_runs)}};
    return {{name, "-", row.limited_by, "best " + g3(b.max_position_error) + " m at " + g3(b.dt) + " s",
             cost_text(b.cost), cpu_text(b.cpu_measured), std::to_string(b.timed_runs)}};
}

// The reference as the table's last row: its error estimate, counted work and CPU.
Cells reference_cells(const TuneSweep& s) {
    return {{"reference (CVODE, rtol " + g3(s.reference_rtol) + ")", "-", "-",
             "estimate " + g3(s.reference_error) + " m", cost_text(s.reference_cost), cpu_text(s.reference_cpu_measured),
             "1"}};
}

// What the words of the "limited by" column mean.
std::string legend_text(const TuneSweep& s) {
    return "limited by: the criterion that the next larger dt failed (output spacing: the largest candidate "
           "passes); none: error floor = at that dt the rms error is above " + g3(s.plateau_ratio) +
           "x the best at " + g3(s.plateau_span) + "x the dt or more, so a smaller dt does not help; work budget = "
           "the run's counted work is more than " + g3(s.max_cost_factor) +
           "x the reference's, and smaller dt cost more still. A dt passes only when the next smaller one passes "
           "too (in a chaotic scene the max error is not monotone in dt); * marks the smallest candidate, which "
           "has none to confirm it. Errors of failing rows: the smallest on the ladder and its dt; work: of that "
           "candidate (>= : a lower bound, the run was stopped). Work is counted and priced by the fixed cost "
           "model (wu, README), and decides; CPU is measured (the minimum of the timed runs; - : not run) and "
           "only reported.";
}

std::string settings_text(const TuneResult& r) {
    const TuneSweep& s = r.sweep;
    std::string t = "scene " + s.scene + ": " + std::to_string(s.particles) + " of " +
                    std::to_string(s.particles_in_scene) + " particles";
    if (s.particles < s.particles_in_scene) t += " (the first " + std::to_string(s.particles) + " in scene order)";
    std::string scalars;
    for (ScalarKind x : s.scalars) scalars += (scalars.empty() ? "" : " and ") + std::string(to_string(x));
    for (const TuneConfig& c : s.configs)
        if (std::find(s.scalars.begin(), s.scalars.end(), c.scalar) == s.scalars.end())
            scalars += std::string(" (and the book's scheme in ") + to_string(c.scalar) + ")";
    t += ", " + std::to_string(s.obstacles) + " obstacles, t_end " + g3(s.t_end) + " s, " + scalars +
         ", candidates dt = " + g3(s.spacing) + " s / k; tolerance " + g3(r.tolerance) + " m\n";
    const double ps = double(s.particles) * s.t_end;
    t += "reference: CVODE at rtol " + g3(s.reference_rtol) + ", error estimate " + g3(s.reference_error) +
         " m (against rtol/100); per particle per simulated second " + g3(double(s.reference_stats.steps) / ps) +
         " steps, " + g3(double(s.reference_stats.rhs_evals) / ps) + " right-hand sides and " +
         g3(double(s.reference_stats.root_evals) / ps) + " root-function evaluations, work " +
         cost_text(s.reference_cost) + "; budget " + g3(s.max_cost_factor) + "x that, " + cost_text(s.max_cost) +
         "; smallest accepted tolerance " + g3(s.min_tolerance) + " m\n";
    return t;
}

}  // namespace

std::string tune_table_text(const TuneResult& r) {
    std::vector<Cells> rows{{header}};
    for (const TuneRow& row : r.rows) rows.push_back(cells_of(r, row));
    rows.push_back(reference_cells(r.sweep));
    std::vector<std::size_t> width(header.size(), 0);
    for (const Cells& c : rows)
        for (std::size_t k = 0; k < c.cols.size(); ++k) width[k] = std::max(width[k], c.cols[k].size());
    std::string t = settings_text(r) + "criteria: " + criterion_text(r.sweep) + "\n\n";
    for (const Cells& c : rows) {
        for (std::size_t k = 0; k < c.cols.size(); ++k)
            t += c.cols[k] + std::string(width[k] - c.cols[k].size() + (k + 1 < c.cols.size() ? 2 : 0), ' ');
        while (!t.empty() && t.back() == ' ') t.pop_back();
        t += "\n";
    }
    return t + "\n" + legend_text(r.sweep) + "\n\n" + r.summary + "\n";
}

std::string tune_markdown(const TuneResult& r, const std::string& title) {
    std::string t = "## " + title + "\n\n" + settings_text(r) + "\n**Criteria.** " + criterion_text(r.sweep) +
                    ". Cost: counted work (particle-steps, force evaluations, contact tests; the reference's steps, "
                    "right-hand sides and root evaluations) priced by the fixed cost model in work units (wu) per "
                    "particle per simulated second; the CPU seconds beside it are measured and decide nothing.\n\n";
    auto line = [](const std::vector<std::string>& c) {
        std::string l = "|";
        for (const std::string& x : c) l += " " + x + " |";
        return l + "\n";
    };
    t += line(header) + line(std::vector<std::string>(header.size(), "---"));
    for (const TuneRow& row : r.rows) t += line(cells_of(r, row).cols);
    t += line(reference_cells(r.sweep).cols);
    t += "\n" + legend_text(r.sweep) + "\n\n**" + r.summary + ".**\n";
    return t;
}

namespace {

nlohmann::json num_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json candidate_json(const TuneCandidate& c) {
    nlohmann::json j;
    j["dt"] = c.dt;
    j["divisor"] = c.divisor;
    j["smallest_candidate"] = c.smallest;
    j["stable"] = c.stable;
    if (!c.stable) j["instability"] = c.instability;
    if (c.abandoned) j["abandoned_at"] = num_or_null(c.t_reached);
    j["step_length"] = c.step_length;
    j["missed_share"] = c.missed_share;
    j["tunnel_safe"] = c.tunnel_safe;
    j["max_position_error"] = num_or_null(c.max_position_error);
    j["rms_position_error"] = num_or_null(c.rms_position_error);
    j["particle_steps"] = c.work.particle_steps;
    j["rhs_evals"] = c.work.rhs_evals;
    j["contact_tests"] = c.work.contact_tests;
    j["cost"] = c.cost;
    j["cpu_measured_s"] = num_or_null(c.cpu_measured);
    j["timed_runs"] = c.timed_runs;
    return j;
}

nlohmann::json choice_json(const TuneResult& r, const TuneRow& row, const TuneCandidate& c) {
    const TuneConfig& cfg = r.sweep.configs[row.config];
    return {{"integrator", to_string(cfg.integrator)}, {"collisions", to_string(cfg.collisions)},
            {"response", to_string(cfg.response)},     {"scalar", to_string(cfg.scalar)}, {"dt", c.dt},
            {"max_position_error", num_or_null(c.max_position_error)}, {"cost", c.cost},
            {"cpu_measured_s", num_or_null(c.cpu_measured)}, {"confirmed", !(r.sweep.confirm && c.smallest)}};
}

nlohmann::json budget_json(const TimestepBudget& b) {
    nlohmann::json j = {{"tolerances", b.tolerances}, {"pilot_dt", b.pilot_dt}, {"max_speed", b.max_speed},
                        {"miss", b.miss}, {"lines", nlohmann::json::array()}};
    for (const BudgetLine& l : b.lines) {
        nlohmann::json x = {{"integrator", to_string(l.integrator)}, {"collisions", to_string(l.collisions)},
                            {"scalar", to_string(l.scalar)}, {"dt_stability", num_or_null(l.stability)},
                            {"dt_tunnelling", num_or_null(l.tunnelling)}, {"order_p", l.fit.p},
                            {"constant_c", l.fit.c}, {"pilot_points", l.fit.points},
                            {"converges", l.fit.converges}};
        x["dt_accuracy"] = nlohmann::json::array();
        x["dt"] = nlohmann::json::array();
        for (std::size_t i = 0; i < l.accuracy.size(); ++i) {
            x["dt_accuracy"].push_back(num_or_null(l.accuracy[i]));
            x["dt"].push_back(num_or_null(l.smallest[i]));
        }
        x["limit"] = l.limit;
        j["lines"].push_back(std::move(x));
    }
    return j;
}

}  // namespace

nlohmann::json to_json(const TuneResult& r) {
    const TuneSweep& s = r.sweep;
    nlohmann::json j;
    j["scene"] = s.scene;
    j["tolerance"] = r.tolerance;
    j["particles"] = s.particles;
    j["particles_in_scene"] = s.particles_in_scene;
    j["t_end"] = s.t_end;
    j["spacing"] = s.spacing;
    j["scalars"] = nlohmann::json::array();
    for (ScalarKind x : s.scalars) j["scalars"].push_back(to_string(x));
    j["max_cost_factor"] = s.max_cost_factor;
    j["confirm"] = s.confirm;
    j["cost_unit"] = "work units (wu, the fixed cost model of README) per particle per simulated second";
    j["cpu_measured_unit"] = "measured CPU seconds per particle per simulated second (reported, not decided on)";
    j["reference"] = {{"solver", "cvode_adams"},
                      {"rtol", s.reference_rtol},
                      {"error_estimate", s.reference_error},
                      {"steps", s.reference_stats.steps},
                      {"rhs_evals", s.reference_stats.rhs_evals},
                      {"root_evals", s.reference_stats.root_evals},
                      {"cost", s.reference_cost},
                      {"cpu_measured_s", s.reference_cpu_measured},
                      {"min_tolerance", s.min_tolerance}};
    j["criteria"] = {{"text", criterion_text(s)},
                     {"max_speed", s.max_speed},
                     {"detection_length", num_or_null(s.detection_length)},
                     {"miss", s.miss},
                     {"max_step_length", num_or_null(s.max_step_length)}};
    j["configurations"] = nlohmann::json::array();
    for (const TuneRow& row : r.rows) {
        const TuneConfig& cfg = s.configs[row.config];
        nlohmann::json c = {{"integrator", to_string(cfg.integrator)}, {"collisions", to_string(cfg.collisions)},
                            {"response", to_string(cfg.response)},     {"scalar", to_string(cfg.scalar)},
                            {"limited_by", row.limited_by}};
        c["passing"] = row.passing ? choice_json(r, row, chosen(r, row)) : nlohmann::json(nullptr);
        c["best"] = choice_json(r, row, best_of(r, row));
        c["candidates"] = nlohmann::json::array();
        for (const TuneCandidate& k : cfg.candidates) c["candidates"].push_back(candidate_json(k));
        j["configurations"].push_back(std::move(c));
    }
    j["recommendation"] = r.recommended ? choice_json(r, r.rows[*r.recommended], chosen(r, r.rows[*r.recommended]))
                                        : nlohmann::json(nullptr);
    j["best"] = choice_json(r, r.rows[r.best], best_of(r, r.rows[r.best]));
    const bool book_passes = r.book && r.rows[*r.book].passing;
    j["book"] = book_passes ? choice_json(r, r.rows[*r.book], chosen(r, r.rows[*r.book])) : nlohmann::json(nullptr);
    j["speedup_vs_book"] = book_passes && r.recommended
                               ? nlohmann::json(chosen(r, r.rows[*r.book]).cost /
                                                chosen(r, r.rows[*r.recommended]).cost)
                               : nlohmann::json(nullptr);
    j["timestep_budget"] = budget_json(s.budget);
    j["summary"] = r.summary;
    return j;
}

}  // namespace eulerlab
