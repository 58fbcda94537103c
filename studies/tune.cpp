#include "studies/tune.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "reference/compare.h"
#include "sim/plan.h"
#include "sim/run.h"
#include "studies/progress.h"

namespace eulerlab {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::string fmt(const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

std::string g3(double v) { return std::isfinite(v) ? fmt("%.3g", v) : std::string(v > 0 ? "inf" : "nan"); }

// ------------------------------------------------------------------------------------
// The scene as tuned: the first n particles, every obstacle, written out explicitly so
// that the layout (drawn from the seeded generator for the whole group) stays the same.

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
    double cost = 0.0;    // CPU s per particle per simulated second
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

ReferenceRun run_reference(const Scene& scene, const TuneOptions& opt) {
    const Plan<double> plan = compile_plan<double>(scene);
    const std::vector<double> times = uniform_sample_times(scene.run.t_end, scene.run.dt);
    ReferenceResult first = integrate_reference(plan, times, opt.reference);
    const ReferenceErrorEstimate est = reference_error_estimate(plan, times, opt.reference, first);
    ReferenceRun r;
    r.error = est.max_position_error;
    r.cost = first.stats.cpu_seconds / (double(plan.particle_count()) * scene.run.t_end);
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

// ------------------------------------------------------------------------------------
// Configurations and candidates.

std::vector<TuneConfig> configurations(const TuneOptions& opt, bool contacts) {
    std::vector<TuneConfig> out;
    for (IntegratorKind k : opt.integrators) {
        // The book's scheme is its one-step impact force; the others take the impulse
        // (the velocity jumps at once), which the swept test needs too.
        const ResponseMode resp = k == IntegratorKind::book ? ResponseMode::force : ResponseMode::impulse;
        out.push_back({k, CollisionMode::discrete, resp, {}});
    }
    if (!opt.swept || !contacts) return out;
    for (IntegratorKind k : opt.integrators)
        if (k != IntegratorKind::book) out.push_back({k, CollisionMode::swept, ResponseMode::impulse, {}});
    return out;
}

Scene candidate_scene(const Scene& base, const TuneConfig& c, double dt) {
    Scene s = base;
    s.run.integrator = c.integrator;
    s.run.collisions = c.collisions;
    s.run.response = c.response;
    s.run.dt = dt;
    return s;
}

// One run of the candidate: its trajectory at the output spacing and its CPU time.
template <class T>
RunOutcome simulate(const Scene& scene, long long every, Trajectory* out) {
    const Plan<T> plan = compile_plan<T>(scene);
    RunOptions ro;
    ro.steps_per_sample = every;
    if (out) return run_simulation<T>(plan, ro, collect_into<T>(*out));
    return run_simulation<T>(plan, ro, [](double, const State<T>&) {});
}

RunOutcome simulate(const Scene& scene, long long every, Trajectory* out) {
    return scene.run.scalar == ScalarKind::f32 ? simulate<float>(scene, every, out)
                                               : simulate<double>(scene, every, out);
}

std::string describe(const Instability& u) {
    char b[512];
    std::snprintf(b, sizeof b, "particle %zu at t = %.4g s (%s)", u.id, u.t, u.cause.c_str());
    return b;
}

double cost_of(const RunOutcome& r, const Scene& s) {
    return r.cpu_seconds / (double(particles_in(s)) * s.run.t_end);
}

TuneCandidate measure(const Scene& base, const TuneConfig& c, int k, const ReferenceRun& ref,
                      double detection_length) {
    TuneCandidate cand;
    cand.divisor = k;
    cand.dt = base.run.dt / double(k);
    const Scene s = candidate_scene(base, c, cand.dt);
    Trajectory tr;
    const RunOutcome r = simulate(s, k, &tr);
    cand.cost = cost_of(r, s);
    cand.step_length = ref.max_speed * cand.dt;
    cand.tunnel_safe = c.collisions == CollisionMode::swept || cand.step_length <= detection_length;
    if (r.instability) {
        cand.stable = false;
        cand.instability = describe(*r.instability);
        cand.max_position_error = cand.rms_position_error = inf;
        return cand;
    }
    const TrajectoryError e = compare_trajectories(tr, ref.trajectory, s.world);
    cand.max_position_error = e.max_position_error;
    cand.rms_position_error = e.rms_position_error;
    return cand;
}

// More timed runs of a candidate that answers some tolerance: its cost is the minimum
// (the run least disturbed by the rest of the machine).
void time_again(const Scene& base, const TuneConfig& c, TuneCandidate& cand, int repetitions) {
    const Scene s = candidate_scene(base, c, cand.dt);
    for (; cand.timed_runs < repetitions; ++cand.timed_runs)
        cand.cost = std::min(cand.cost, cost_of(simulate(s, cand.divisor, nullptr), s));
}

void sweep_config(const Scene& base, TuneConfig& c, const std::vector<double>& tolerances, const TuneOptions& opt,
                  const ReferenceRun& ref, double detection_length, Progress& progress) {
    std::vector<bool> answered(tolerances.size(), false);
    const double tightest = *std::min_element(tolerances.begin(), tolerances.end());
    std::vector<int> ks = opt.divisors;
    std::sort(ks.begin(), ks.end());
    for (std::size_t j = 0; j < ks.size(); ++j) {
        TuneCandidate cand = measure(base, c, ks[j], ref, detection_length);
        bool first_pass = false;
        for (std::size_t t = 0; t < tolerances.size(); ++t)
            if (!answered[t] && cand.passes(tolerances[t])) answered[t] = first_pass = true;
        if (first_pass) time_again(base, c, cand, opt.repetitions);
        c.candidates.push_back(std::move(cand));
        progress.tick();
        if (!opt.whole_ladder && c.candidates.back().passes(tightest)) {
            progress.tick(static_cast<long long>(ks.size() - j - 1));
            return;
        }
    }
}

void check_options(const std::vector<double>& tolerances, const TuneOptions& opt) {
    if (tolerances.empty()) throw TuneRefused("tune: no tolerance given");
    for (double t : tolerances)
        if (!(t > 0.0) || !std::isfinite(t)) throw TuneRefused("tune: the tolerance must be a positive number of metres");
    if (opt.divisors.empty()) throw TuneRefused("tune: no candidate dt");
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

std::string TuneConfig::label() const {
    std::string l = to_string(integrator);
    if (collisions == CollisionMode::swept) l += "/swept";
    return l;
}

TuneSweep sweep_scene(const Scene& scene, const std::vector<double>& tolerances, const TuneOptions& opt) {
    check_options(tolerances, opt);
    TuneSweep sw;
    sw.scene = scene.source;
    sw.particles_in_scene = particles_in(scene);
    sw.particles = particles_to_tune(scene, opt);
    Scene base = with_first_particles(scene, sw.particles);
    if (opt.t_end > 0.0) base.run.t_end = opt.t_end;
    if (!step_count(base.run.t_end, base.run.dt))
        throw TuneRefused("tune: t_end " + g3(base.run.t_end) + " s is not a whole number of steps of " +
                          g3(base.run.dt) + " s");
    sw.t_end = base.run.t_end;
    sw.spacing = base.run.dt;
    sw.scalar = base.run.scalar;
    sw.obstacles = base.obstacle.size();
    sw.has_contacts = base.ground.has_value() || !base.obstacle.empty();
    sw.reference_rtol = opt.reference.rtol;

    const ReferenceRun ref = run_reference(base, opt);
    sw.reference_error = ref.error;
    sw.reference_cost = ref.cost;
    sw.max_speed = ref.max_speed;
    sw.min_tolerance = opt.refuse_factor * ref.error;
    refuse_below_resolution(sw, *std::min_element(tolerances.begin(), tolerances.end()));
    sw.detection_length = detection_length_of(base);

    sw.configs = configurations(opt, sw.has_contacts);
    Progress progress("tune " + scene.source, static_cast<long long>(sw.configs.size() * opt.divisors.size()));
    for (TuneConfig& c : sw.configs) sweep_config(base, c, tolerances, opt, ref, sw.detection_length, progress);
    return sw;
}

// ------------------------------------------------------------------------------------
// Reading the answer.

namespace {

std::string failed_criteria(const TuneCandidate& c, double tolerance) {
    std::string s;
    auto add = [&](const char* w) { s += (s.empty() ? "" : "+") + std::string(w); };
    if (!c.stable) add("stability");
    if (!c.tunnel_safe) add("tunnelling");
    if (c.stable && c.max_position_error > tolerance) add("accuracy");
    return s;
}

TuneRow evaluate_config(const TuneConfig& c, std::size_t index, double tolerance) {
    TuneRow row;
    row.config = index;
    for (std::size_t j = 0; j < c.candidates.size(); ++j) {
        if (c.candidates[j].max_position_error < c.candidates[row.best].max_position_error) row.best = j;
        if (!row.passing && c.candidates[j].passes(tolerance)) row.passing = j;
    }
    if (!row.passing) row.limited_by = "nothing passes (smallest dt: " + failed_criteria(c.candidates.back(), tolerance) + ")";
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

std::string cost_text(double c) { return g3(c * 1e6) + " us"; }

std::string configuration_text(const TuneResult& r, const TuneRow& row, const TuneCandidate& c) {
    const TuneConfig& cfg = r.sweep.configs[row.config];
    return std::string(to_string(cfg.integrator)) + " at dt = " + g3(c.dt) + " s with " + to_string(cfg.collisions) +
           " collisions (" + to_string(cfg.response) + " response)";
}

std::string summary_of(const TuneResult& r) {
    if (r.recommended) {
        const TuneRow& row = r.rows[*r.recommended];
        const TuneCandidate& c = chosen(r, row);
        std::string s = "recommended: " + configuration_text(r, row, c) + ": max error " + g3(c.max_position_error) +
                        " m <= " + g3(r.tolerance) + " m, cost " + cost_text(c.cost) +
                        " CPU per particle per simulated second";
        if (r.book && r.rows[*r.book].passing && *r.book != *r.recommended)
            s += ", " + g3(chosen(r, r.rows[*r.book]).cost / c.cost) + "x cheaper than the book's scheme at its own "
                 "passing dt of " + g3(chosen(r, r.rows[*r.book]).dt) + " s";
        return s;
    }
    const TuneRow& row = r.rows[r.best];
    const TuneCandidate& c = best_of(r, row);
    return "no configuration meets " + g3(r.tolerance) + " m; the best is " + configuration_text(r, row, c) +
           " with error " + g3(c.max_position_error) + " m (cost " + cost_text(c.cost) + ")";
}

}  // namespace

TuneResult evaluate_sweep(const TuneSweep& sweep, double tolerance) {
    TuneResult r;
    r.sweep = sweep;
    r.tolerance = tolerance;
    for (std::size_t i = 0; i < sweep.configs.size(); ++i) {
        r.rows.push_back(evaluate_config(sweep.configs[i], i, tolerance));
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
    if (std::isfinite(s.detection_length))
        t += "(b) no head-on tunnelling with discrete collisions: v_max dt <= min(R + r + tol) = " +
             g3(s.detection_length) + " m with v_max = " + g3(s.max_speed) +
             " m/s (fastest sample or impact of the reference run), i.e. dt <= " +
             g3(s.detection_length / s.max_speed) + " s; void for swept collisions; ";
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

const std::vector<std::string> header{"configuration", "largest passing dt", "limited by", "max error",
                                      "cost/(particle*s)", "runs"};

Cells cells_of(const TuneResult& r, const TuneRow& row) {
    const TuneConfig& cfg = r.sweep.configs[row.config];
    const std::string name = cfg.label() + (cfg.response == ResponseMode::force ? " (force)" : "");
    if (row.passing) {
        const TuneCandidate& c = chosen(r, row);
        return {{name, g3(c.dt) + " s", row.limited_by, g3(c.max_position_error) + " m", cost_text(c.cost),
                 std::to_string(c.timed_runs)}};
    }
    const TuneCandidate& b = best_of(r, row);
    return {{name, "-", row.limited_by, "best " + g3(b.max_position_error) + " m at " + g3(b.dt) + " s",
             cost_text(b.cost), std::to_string(b.timed_runs)}};
}

std::string settings_text(const TuneResult& r) {
    const TuneSweep& s = r.sweep;
    std::string t = "scene " + s.scene + ": " + std::to_string(s.particles) + " of " +
                    std::to_string(s.particles_in_scene) + " particles";
    if (s.particles < s.particles_in_scene) t += " (the first " + std::to_string(s.particles) + " in scene order)";
    t += ", " + std::to_string(s.obstacles) + " obstacles, t_end " + g3(s.t_end) + " s, " + to_string(s.scalar) +
         ", candidates dt = " + g3(s.spacing) + " s / k; tolerance " + g3(r.tolerance) + " m\n";
    t += "reference: CVODE at rtol " + g3(s.reference_rtol) + ", error estimate " + g3(s.reference_error) +
         " m (against rtol/100), cost " + cost_text(s.reference_cost) + " per particle per simulated second; "
         "smallest accepted tolerance " + g3(s.min_tolerance) + " m\n";
    return t;
}

}  // namespace

std::string tune_table_text(const TuneResult& r) {
    std::vector<Cells> rows{{header}};
    for (const TuneRow& row : r.rows) rows.push_back(cells_of(r, row));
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
    return t + "\n" + r.summary + "\n";
}

std::string tune_markdown(const TuneResult& r, const std::string& title) {
    std::string t = "# " + title + "\n\n" + settings_text(r) + "\n**Criteria.** " + criterion_text(r.sweep) +
                    ". Cost: CPU seconds of the stepping per particle per simulated second, the minimum of the timed "
                    "runs.\n\n";
    auto line = [](const std::vector<std::string>& c) {
        std::string l = "|";
        for (const std::string& x : c) l += " " + x + " |";
        return l + "\n";
    };
    t += line(header) + line(std::vector<std::string>(header.size(), "---"));
    for (const TuneRow& row : r.rows) t += line(cells_of(r, row).cols);
    t += "\n**" + r.summary + ".**\n";
    return t;
}

namespace {

nlohmann::json num_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json candidate_json(const TuneCandidate& c) {
    nlohmann::json j;
    j["dt"] = c.dt;
    j["divisor"] = c.divisor;
    j["stable"] = c.stable;
    if (!c.stable) j["instability"] = c.instability;
    j["step_length"] = c.step_length;
    j["tunnel_safe"] = c.tunnel_safe;
    j["max_position_error"] = num_or_null(c.max_position_error);
    j["rms_position_error"] = num_or_null(c.rms_position_error);
    j["cost"] = c.cost;
    j["timed_runs"] = c.timed_runs;
    return j;
}

nlohmann::json choice_json(const TuneResult& r, const TuneRow& row, const TuneCandidate& c) {
    const TuneConfig& cfg = r.sweep.configs[row.config];
    return {{"integrator", to_string(cfg.integrator)}, {"collisions", to_string(cfg.collisions)},
            {"response", to_string(cfg.response)},     {"dt", c.dt},
            {"max_position_error", num_or_null(c.max_position_error)}, {"cost", c.cost}};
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
    j["scalar"] = to_string(s.scalar);
    j["cost_unit"] = "CPU seconds per particle per simulated second";
    j["reference"] = {{"solver", "cvode_adams"}, {"rtol", s.reference_rtol}, {"error_estimate", s.reference_error},
                      {"cost", s.reference_cost}, {"min_tolerance", s.min_tolerance}};
    j["criteria"] = {{"text", criterion_text(s)}, {"max_speed", s.max_speed},
                     {"detection_length", num_or_null(s.detection_length)}};
    j["configurations"] = nlohmann::json::array();
    for (const TuneRow& row : r.rows) {
        const TuneConfig& cfg = s.configs[row.config];
        nlohmann::json c = {{"integrator", to_string(cfg.integrator)}, {"collisions", to_string(cfg.collisions)},
                            {"response", to_string(cfg.response)},     {"limited_by", row.limited_by}};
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
    j["summary"] = r.summary;
    return j;
}

}  // namespace eulerlab
