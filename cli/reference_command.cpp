#include "cli/reference_command.h"

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli/cli_common.h"
#include "cli/output_files.h"
#include "cli/resource_check.h"
#include "reference/compare.h"
#include "reference/reference.h"
#include "sim/csv.h"
#include "sim/plan.h"
#include "sim/run.h"
#include "studies/budget.h"
#include "studies/perturbed_ensemble.h"
#include "sim/worker_pool.h"
#include "studies/comparison.h"

namespace eulerlab::cli {

namespace {

constexpr double min_rtol = 1e-14, max_rtol = 1e-2;  // reference relative tolerance
constexpr double min_atol = 1e-16, max_atol = 1.0;   // m and m/s

struct SolverArgs {
    double rtol = 1e-10, atol = 1e-12;
    std::string solver = "cvode";
};

struct ReferenceArgs {
    SceneOptions scene;
    SolverArgs solver;
    std::string output, events, summary;
};

struct CompareArgs {
    SceneOptions scene;
    SolverArgs solver;
    std::string output, events, reference_events, summary, plot;
    int plot_particles = 4;
    bool budget = false;
    std::string budget_csv;
    bool growth = false;
    double perturbation = 1e-6;
    std::string dist_plot;
};

void add_solver_options(CLI::App& cmd, SolverArgs& a) {
    cmd.add_option("--rtol", a.rtol, "reference relative tolerance (default 1e-10)");
    cmd.add_option("--atol", a.atol, "reference absolute tolerance, m and m/s (default 1e-12)");
    cmd.add_option("--solver", a.solver, "cvode (Adams), cvode_bdf, arkode, gsl (rk8pd)");
}

// The reference integrates particles independently on run.threads threads (the machine's
// cores when the scene leaves it open); its results do not depend on the number.
ReferenceOptions reference_options(const SolverArgs& a, const Scene& scene) {
    ReferenceOptions o;
    o.threads = scene.run.threads > 0 ? scene.run.threads : machine_threads();
    const std::optional<ReferenceSolver> s = parse_reference_solver(a.solver);
    if (!s) throw CommandError(exit_usage, "--solver " + a.solver + ": expected cvode, cvode_bdf, arkode or gsl");
    // Tighter than these the solvers meet only rounding (double's eps is 2.2e-16); looser,
    // the reference is no longer a yardstick for the simulator's error.
    const auto in_range = [](const char* option, double v, double lo, double hi) {
        if (v >= lo && v <= hi) return;
        char b[160];
        std::snprintf(b, sizeof b, "%s %g: must be in [%g, %g]", option, v, lo, hi);
        throw CommandError(exit_usage, b);
    };
    in_range("--rtol", a.rtol, min_rtol, max_rtol);
    in_range("--atol", a.atol, min_atol, max_atol);
    o.solver = *s;
    o.rtol = a.rtol;
    o.atol = a.atol;
    return o;
}

// A reference that cannot go on is a numerical failure of the scene, told like an
// unstable run (exit 3): which particle, when, its state, why.
CommandError reference_unstable(const Scene& scene, const ReferenceFailure& e) {
    char b[128];
    std::snprintf(b, sizeof b, ": unstable: particle %zu at t = %.6g s in the reference: ", e.particle(), e.time());
    return CommandError(exit_unstable, scene.source + b + e.detail() + "; nothing was written");
}

// The reference has no step to blow up, but a scene can still put a particle beyond the
// bounds that make a run unstable (stability.h): refused alike, at the first such sample.
void check_reference_bounds(const Scene& scene, const Trajectory& tr) {
    for (std::size_t k = 0; k < tr.t.size(); ++k) {
        const State<double>& s = tr.samples[k];
        for (std::size_t i = 0; i < s.size(); ++i) {
            const bool bad = !(std::fabs(s.x[i]) <= unstable_position && std::fabs(s.y[i]) <= unstable_position &&
                               std::hypot(s.vx[i], s.vy[i]) <= unstable_speed);
            if (!bad) continue;
            throw unstable_run(scene, Instability{i, tr.t[k], s.x[i], s.y[i], s.vx[i], s.vy[i],
                                                  "the reference's solution of the scene goes there (look at the "
                                                  "initial state and the forces)"});
        }
    }
}

template <class F>
auto guard_reference(const Scene& scene, F&& f) {
    try {
        return f();
    } catch (const ReferenceFailure& e) {
        throw reference_unstable(scene, e);
    } catch (const std::invalid_argument& e) {
        throw CommandError(exit_usage, std::string("reference: ") + e.what());
    }
}

void write_trajectory(std::FILE* f, const Trajectory& tr, ScalarKind scalar) {
    write_trajectory_header(f);
    for (std::size_t k = 0; k < tr.t.size(); ++k) {
        if (stored_as_float(scalar)) {
            State<float> s;
            s.x.assign(tr.samples[k].x.begin(), tr.samples[k].x.end());
            s.y.assign(tr.samples[k].y.begin(), tr.samples[k].y.end());
            s.vx.assign(tr.samples[k].vx.begin(), tr.samples[k].vx.end());
            s.vy.assign(tr.samples[k].vy.begin(), tr.samples[k].vy.end());
            write_trajectory_rows(f, tr.t[k], s);
        } else {
            write_trajectory_rows(f, tr.t[k], tr.samples[k]);
        }
    }
}

nlohmann::json stats_json(const ReferenceStats& s, std::size_t particles, double t_end) {
    const double work = double(particles) * t_end;
    return {{"steps", s.steps},
            {"rhs_evals", s.rhs_evals},
            {"root_evals", s.root_evals},
            {"reinits", s.reinits},
            {"events", s.events},
            {"interpolated_samples", s.interpolated},
            {"cpu_seconds", s.cpu_seconds},
            {"us_per_particle", particles ? 1e6 * s.cpu_seconds / double(particles) : 0.0},
            {"rhs_evals_per_particle_second", work > 0 ? double(s.rhs_evals) / work : 0.0}};
}

void run_reference(const ReferenceArgs& a) {
    Scene scene = load_scene(a.scene);
    const long long every = steps_per_sample(scene, a.scene.sample_dt);
    const ReferenceOptions opt = reference_options(a.solver, scene);
    OutputSet outputs;
    std::FILE* out = outputs.add("-o", a.output);
    std::FILE* ev = outputs.add("--events", a.events);
    std::FILE* sum = outputs.add("--summary", a.summary);
    check_resources(memory_estimate(scene, every, Command::reference),
                    {{out, csv_bytes(scene, every, trajectory_row_bytes(ScalarKind::f64)), a.output}}, outputs,
                    a.scene.force);
    const Plan<double> plan = compile_plan<double>(scene);
    const ReferenceResult r =
        guard_reference(scene, [&] { return integrate_reference(plan, run_sample_times(scene, every), opt); });
    check_reference_bounds(scene, r.trajectory);
    // The reference always computes in double; its CSV is written in double.
    if (out) write_trajectory(out, r.trajectory, ScalarKind::f64);
    if (ev) write_events(ev, r.trajectory.events, ScalarKind::f64);
    if (sum) {
        nlohmann::json j = stats_json(r.stats, plan.particle_count(), scene.run.t_end);
        j["scene"] = scene.source;
        j["solver"] = to_string(opt.solver);
        j["rtol"] = opt.rtol;
        j["atol"] = opt.atol;
        j["rest_speed"] = opt.rest_speed;
        std::fputs((j.dump(2) + "\n").c_str(), sum);
    }
    outputs.commit();
}

// An error is reported as a number only when it is at least 10x the reference's own
// error estimate; otherwise it is below what the reference can resolve.
nlohmann::json resolved_or_null(double err, double ref_err, std::vector<std::string>& unresolved, const char* name) {
    if (err >= 10.0 * ref_err) return err;
    unresolved.push_back(name);
    return nullptr;
}

nlohmann::json horizon_json(const Horizon& h) {
    return {{"threshold", h.threshold}, {"p10", h.p10}, {"median", h.median}, {"p90", h.p90},
            {"never_exceeded", h.never_exceeded}, {"particles", h.particles}};
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json ks_json(const KsResult& r) {
    return {{"ks_distance", r.distance}, {"p_value", r.p_value}, {"critical_5", r.critical_5}};
}

double mean(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / double(v.size());
}

void print_ks(const char* what, const KsResult& r) {
    std::printf("  %s, book against reference: KS distance %.4g (%s at 5 %%: critical %.4g, p = %.3g)\n", what,
                r.distance, r.distance > r.critical_5 ? "differ" : "agree", r.critical_5, r.p_value);
}

void print_growth(const PerturbedEnsemble& e, const Horizon& book) {
    const GrowthFit& g = e.fit;
    std::printf("  perturbed reference (every start moved %g m): horizon 10th percentile %s s, median %s s, 90th %s s; "
                "median separation at most %.3g times the perturbation (at %g s)\n",
                e.perturbation, horizon_text(e.horizon, 0.1).c_str(), horizon_text(e.horizon, 0.5).c_str(),
                horizon_text(e.horizon, 0.9).c_str(), e.growth_factor, e.growth_factor_time);
    if (!std::isfinite(g.rate)) {
        std::printf("  growth rate: no exponential range (the median separation grows less than 2.5x, or over fewer "
                    "than 3 samples)\n");
        return;
    }
    std::printf("  growth rate %.4g +- %.2g 1/s (median separation, %zu samples %g-%g s); ln(%g m / %g m)/rate = "
                "%.4g s, book's median horizon %s s\n",
                g.rate, g.rate_se, g.points, g.t_begin, g.t_end, book.threshold, e.perturbation, g.horizon,
                horizon_text(book, 0.5).c_str());
}

nlohmann::json growth_json(const PerturbedEnsemble& e) {
    const GrowthFit& g = e.fit;
    return {{"perturbation", e.perturbation},
            {"rate", finite_or_null(g.rate)},
            {"rate_se", finite_or_null(g.rate_se)},
            {"fit_t_begin", finite_or_null(g.t_begin)},
            {"fit_t_end", finite_or_null(g.t_end)},
            {"fit_points", g.points},
            {"growth_factor", e.growth_factor},
            {"growth_factor_time", e.growth_factor_time},
            {"lyapunov_horizon", finite_or_null(g.horizon)},
            {"horizon", horizon_json(e.horizon)},
            {"reference_rhs_evals", e.stats.rhs_evals}};
}

void run_compare(const CompareArgs& a) {
    Scene scene = load_scene(a.scene);
    const long long every = steps_per_sample(scene, a.scene.sample_dt);
    const ReferenceOptions opt = reference_options(a.solver, scene);
    if (a.plot_particles < 1) throw CommandError(exit_usage, "--plot-particles must be >= 1");
    // Smaller than 1e-9 m the perturbation drowns in the reference's own error; from 0.1 m
    // on it is no longer small against the 1 m of the horizon.
    if (!(a.perturbation >= 1e-9 && a.perturbation <= 0.1))
        throw CommandError(exit_usage, "--perturbation " + format_number(a.perturbation) + ": must be in [1e-09, 0.1] m");
    OutputSet outputs;
    std::FILE* out = outputs.add("-o", a.output);
    std::FILE* ev = outputs.add("--events", a.events);
    std::FILE* rev = outputs.add("--reference-events", a.reference_events);
    std::FILE* sum = outputs.add("--summary", a.summary);
    std::FILE* bcsv = outputs.add("--budget-csv", a.budget_csv);
    // gnuplot writes the plot's files: under temporary names, committed with the others.
    const std::string plot_tmp = a.plot.empty() ? "" : a.plot + ".tmp." + std::to_string(::getpid());
    if (!a.plot.empty())
        for (const char* suffix : {"-compare.csv", ".png", ".svg"})
            outputs.adopt("--plot", a.plot + suffix, plot_tmp + suffix);
    const std::string dist_tmp = a.dist_plot.empty() ? "" : a.dist_plot + ".tmp." + std::to_string(::getpid());
    if (!a.dist_plot.empty())
        for (const char* suffix : {"-distribution.csv", "-distribution.png", "-distribution.svg"})
            outputs.adopt("--dist-plot", a.dist_plot + suffix, dist_tmp + suffix);
    // The error budget simulates its variants one at a time: one trajectory more.
    // The perturbed ensemble integrates the reference once more (held twice while it is assembled).
    const int extra = (a.budget || !a.budget_csv.empty() ? 1 : 0) + (a.growth ? 2 : 0);
    check_resources(memory_estimate(scene, every, Command::compare, extra),
                    {{out, csv_bytes(scene, every, error_row_bytes), a.output}}, outputs, a.scene.force);
    const Comparison c = guard_reference(scene, [&] { return compare_scene(scene, every, opt); });
    if (c.sim_run.instability) throw unstable_run(scene, *c.sim_run.instability);
    check_reference_bounds(scene, c.reference.trajectory);
    const Trajectory& sim = c.sim;
    const RunOutcome& so = c.sim_run;
    const ReferenceResult& ref = c.reference;
    const ReferenceErrorEstimate& est = c.estimate;
    const TrajectoryError& err = c.error;
    const EventMatch& em = c.events;
    const std::size_t particles = c.particles;
    const double ref_err = est.max_position_error;
    std::vector<std::string> unresolved;
    nlohmann::json j;
    j["scene"] = scene.source;
    j["max_position_error"] = resolved_or_null(err.max_position_error, ref_err, unresolved, "max_position_error");
    j["rms_position_error"] = resolved_or_null(err.rms_position_error, ref_err, unresolved, "rms_position_error");
    j["final_position_error"] = resolved_or_null(err.final_position_error, ref_err, unresolved, "final_position_error");
    j["max_velocity_error"] =
        resolved_or_null(err.max_velocity_error, est.max_velocity_error, unresolved, "max_velocity_error");
    j["unresolved"] = unresolved;
    j["raw_errors"] = {{"max_position_error", err.max_position_error}, {"rms_position_error", err.rms_position_error},
                       {"final_position_error", err.final_position_error},
                       {"max_velocity_error", err.max_velocity_error}};
    j["events_sim"] = em.impacts_a;
    j["events_reference"] = em.impacts_b;
    j["wraps_sim"] = em.wraps_a;
    j["wraps_reference"] = em.wraps_b;
    j["first_event_time_error"] = em.first_impact_time_error_max;
    j["first_event_time_error_mean"] = em.first_impact_time_error_mean;
    j["first_event_particles_matched"] = em.particles_matched;
    j["first_event_particles_unmatched"] = em.particles_unmatched;
    j["first_event_target_mismatches"] = em.first_target_mismatches;
    j["reference_error_estimate"] = ref_err;
    j["reference_velocity_error_estimate"] = est.max_velocity_error;
    j["sim_seconds"] = so.cpu_seconds;
    j["reference_seconds"] = ref.stats.cpu_seconds;
    j["reference"] = stats_json(ref.stats, particles, scene.run.t_end);
    j["integrator"] = to_string(scene.run.integrator);
    j["dt"] = scene.run.dt;
    j["scalar"] = to_string(scene.run.scalar);
    j["collisions"] = to_string(scene.run.collisions);
    j["response"] = to_string(effective_response(scene.run));
    j["rtol"] = opt.rtol;
    j["atol"] = opt.atol;
    j["solver"] = to_string(opt.solver);
    j["particles"] = particles;
    j["samples"] = sim.t.size();

    // A summary a reader can trust: the reference's own error first.
    auto show = [&](const char* name, double v, const char* unit, double floor) {
        if (v >= 10.0 * floor) std::printf("  %-24s %12.6g %s\n", name, v, unit);
        else std::printf("  %-24s %12s (below 10x the reference's error estimate %.3g %s)\n", name, "unresolved",
                         floor, unit);
    };
    std::printf("compare %s: %s, dt %g s, %s, %s collisions, %s response, %zu particles, %zu samples\n",
                scene.source.c_str(), to_string(scene.run.integrator), scene.run.dt, to_string(scene.run.scalar),
                to_string(scene.run.collisions), to_string(effective_response(scene.run)), particles,
                sim.t.size());
    std::printf("  reference: %s rtol %g atol %g; its error estimate (against rtol/100) %.3g m, %.3g m/s\n",
                to_string(opt.solver), opt.rtol, opt.atol, ref_err, est.max_velocity_error);
    show("max position error", err.max_position_error, "m", ref_err);
    show("rms position error", err.rms_position_error, "m", ref_err);
    show("final position error", err.final_position_error, "m", ref_err);
    show("max velocity error", err.max_velocity_error, "m/s", est.max_velocity_error);
    std::printf("  impacts: simulator %zu, reference %zu; first impact time error max %.4g s (mean %.4g s, %zu "
                "particles matched, %zu in one run only)\n",
                em.impacts_a, em.impacts_b, em.first_impact_time_error_max, em.first_impact_time_error_mean,
                em.particles_matched, em.particles_unmatched);
    std::printf("  cost: simulator %.4g s CPU, reference %.4g s CPU (%ld RHS evaluations, %.4g per particle-second)\n",
                so.cpu_seconds, ref.stats.cpu_seconds, ref.stats.rhs_evals,
                j["reference"]["rhs_evals_per_particle_second"].get<double>());

    const Horizon& h = c.horizon;
    std::printf("  horizon (error > %g m): 10th percentile %s s, median %s s, 90th %s s over particles (%zu of %zu "
                "never exceed it)\n",
                h.threshold, horizon_text(h, 0.1).c_str(), horizon_text(h, 0.5).c_str(), horizon_text(h, 0.9).c_str(),
                h.never_exceeded, h.particles);
    j["horizon"] = horizon_json(h);
    const DistributionAgreement& d = c.distributions;
    print_ks("final x", d.final_x);
    print_ks("impacts per particle", d.impacts);
    char fast[64];
    std::snprintf(fast, sizeof fast, "impacts at >= %.3g m/s (2 g dt)", d.min_speed);
    print_ks(fast, d.fast_impacts);
    j["distributions"] = {{"final_x", ks_json(d.final_x)},
                          {"impacts", ks_json(d.impacts)},
                          {"fast_impacts", ks_json(d.fast_impacts)},
                          {"fast_impact_speed", d.min_speed},
                          {"mean_impacts_sim", mean(d.impacts_a)},
                          {"mean_impacts_reference", mean(d.impacts_b)},
                          {"mean_fast_impacts_sim", mean(d.fast_impacts_a)},
                          {"mean_fast_impacts_reference", mean(d.fast_impacts_b)}};
    if (a.growth) {
        EnsembleOptions eo;
        eo.perturbation = a.perturbation;
        eo.seed = scene.run.seed;
        const Plan<double> plan = compile_plan<double>(scene);
        const PerturbedEnsemble e = guard_reference(scene, [&] { return perturbed_ensemble(plan, ref.trajectory, opt, eo); });
        print_growth(e, h);
        j["growth"] = growth_json(e);
    }
    if (a.budget || bcsv) {
        // Every row against the reference computed above: one integration for the table.
        const ErrorBudget b = error_budget(scene, every, ref.trajectory, &sim, {1.0, ref_err});
        print_budget(stdout, b);
        j["budget"] = budget_json(b);
        if (bcsv) write_budget_csv(bcsv, b);
    }
    if (out) write_comparison_csv(out, c, scene.world);
    if (ev) write_events(ev, sim.events, scene.run.scalar);
    if (rev) write_events(rev, ref.trajectory.events, ScalarKind::f64);
    if (!a.plot.empty()) plot_comparison(plot_tmp, c, scene, to_string(opt.solver), a.plot_particles);
    if (!a.dist_plot.empty())
        plot_distributions(dist_tmp, d, scene.source + ": " + to_string(scene.run.integrator) + ", dt " +
                                            format_number(scene.run.dt) + " s, against " + to_string(opt.solver));
    if (sum) std::fputs((j.dump(2) + "\n").c_str(), sum);
    outputs.commit();
}

}  // namespace

void register_reference_commands(CLI::App& app, int& exit_code) {
    auto ra = std::make_shared<ReferenceArgs>();
    CLI::App* ref = app.add_subcommand("reference", "integrate the same scene with the reference solver");
    add_scene_options(*ref, ra->scene, false);
    add_solver_options(*ref, ra->solver);
    ref->add_option("-o", ra->output, "trajectory CSV (t,id,x,y,vx,vy; - for stdout)");
    ref->add_option("--events", ra->events, "impact events CSV");
    ref->add_option("--summary", ra->summary, "JSON: solver, tolerances, steps, RHS and root evaluations, CPU");
    ref->callback([ra, &exit_code] {
        run_reference(*ra);
        exit_code = exit_ok;
    });

    auto ca = std::make_shared<CompareArgs>();
    CLI::App* cmp = app.add_subcommand("compare", "simulator and reference side by side: errors, events, costs");
    add_scene_options(*cmp, ca->scene, true);
    add_solver_options(*cmp, ca->solver);
    cmp->add_option("-o", ca->output, "error CSV: t,id,x_sim,y_sim,x_ref,y_ref,position_error,velocity_error");
    cmp->add_option("--events", ca->events, "the simulator's impact events CSV");
    cmp->add_option("--reference-events", ca->reference_events, "the reference's impact events CSV");
    cmp->add_option("--summary", ca->summary, "JSON summary: errors, event matching, costs, settings");
    cmp->add_option("--plot", ca->plot, "draw PREFIX.png/.svg (trajectories and error against time)");
    cmp->add_option("--plot-particles", ca->plot_particles, "particles drawn by --plot (default 4)");
    cmp->add_flag("--budget", ca->budget,
                  "error budget: switch one choice at a time against the same reference, print the table "
                  "(and add it to --summary as \"budget\")");
    cmp->add_option("--budget-csv", ca->budget_csv, "write the error budget table as CSV (implies --budget)");
    cmp->add_flag("--growth", ca->growth,
                  "perturbed ensemble: the reference again from starts moved by --perturbation, the separation's "
                  "growth rate and the horizon it predicts (\"growth\" in --summary)");
    cmp->add_option("--perturbation", ca->perturbation, "m, of --growth (default 1e-6)");
    cmp->add_option("--dist-plot", ca->dist_plot,
                    "draw PREFIX-distribution.png/.svg: final x and impacts per particle, book and reference CDFs");
    cmp->callback([ca, &exit_code] {
        run_compare(*ca);
        exit_code = exit_ok;
    });
}

}  // namespace eulerlab::cli
