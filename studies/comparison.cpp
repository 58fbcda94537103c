#include "studies/comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "sim/csv.h"
#include "sim/plan.h"
#include "studies/gnuplot.h"
#include "studies/sim_runs.h"

namespace eulerlab {

std::vector<double> run_sample_times(const Scene& scene, long long every) {
    const long long n = step_count(scene.run.t_end, scene.run.dt).value();
    std::vector<double> t{0.0};
    for (long long k = every; k < n; k += every) t.push_back(step_time(k, scene.run.dt));
    t.push_back(step_time(n, scene.run.dt));
    return t;
}

namespace {

// The run's CPU time is its own thread's when it ran on one thread, without the sinks as
// run_simulation counts it: the process clock that run_simulation reads would also count
// whatever else the process runs at the time (the report runs its comparisons beside
// its studies). A run on several threads keeps the process clock.
template <class T>
RunOutcome simulate(const Scene& scene, long long every, Trajectory& tr) {
    const Plan<T> plan = compile_plan<T>(scene);
    const SampleSink<T> keep = collect_into<T>(tr);
    double sinks = 0.0;
    const double c0 = sim_runs::thread_cpu_seconds();
    RunOutcome r = run_simulation<T>(plan, RunOptions{every, true}, [&](double t, const State<T>& s) {
        const double s0 = sim_runs::thread_cpu_seconds();
        keep(t, s);
        sinks += sim_runs::thread_cpu_seconds() - s0;
    });
    if (r.threads == 1) r.cpu_seconds = sim_runs::thread_cpu_seconds() - c0 - sinks;
    tr.events = r.events;
    return r;
}

}  // namespace

RunOutcome simulate_scene(const Scene& scene, long long every, Trajectory& out) {
    return stored_as_float(scene.run.scalar) ? simulate<float>(scene, every, out) : simulate<double>(scene, every, out);
}

Comparison compare_scene(const Scene& scene, long long every, const ReferenceOptions& opt) {
    Comparison c;
    c.sim_run = simulate_scene(scene, every, c.sim);
    if (c.sim_run.instability) return c;
    const Plan<double> plan = compile_plan<double>(scene);
    c.particles = plan.particle_count();
    c.reference = integrate_reference(plan, c.sim.t, opt);
    c.estimate = reference_error_estimate(plan, c.sim.t, opt, c.reference);
    c.error = compare_trajectories(c.sim, c.reference.trajectory, scene.world);
    c.events = match_events(c.sim, c.reference.trajectory, plan.particle_count());
    c.horizon = horizon_of(particle_errors(c.sim, c.reference.trajectory, scene.world, 1.0), scene.run.t_end, 1.0);
    const double g = plan.gravity ? std::hypot(plan.gravity->gx, plan.gravity->gy) : 0.0;
    c.distributions =
        distribution_agreement(c.sim, c.reference.trajectory, c.particles, visible_impact_speed(g, scene.run.dt));
    return c;
}

namespace {

// One row t,id,x_sim,y_sim,x_ref,y_ref,position_error,velocity_error of sample k, particle i.
void write_comparison_row(std::FILE* f, const Comparison& c, const WorldDef& world, std::size_t k, std::size_t i) {
    const State<double>& a = c.sim.samples[k];
    const State<double>& b = c.reference.trajectory.samples[k];
    const double dv = std::hypot(a.vx[i] - b.vx[i], a.vy[i] - b.vy[i]);
    std::fprintf(f, "%s,%zu,%s,%s,%s,%s,%s,%s\n", format_number(c.sim.t[k]).c_str(), i, format_number(a.x[i]).c_str(),
                 format_number(a.y[i]).c_str(), format_number(b.x[i]).c_str(), format_number(b.y[i]).c_str(),
                 format_number(position_difference(a, b, i, world)).c_str(), format_number(dv).c_str());
}

constexpr const char* comparison_columns = "t,id,x_sim,y_sim,x_ref,y_ref,position_error,velocity_error";

// The same rows for gnuplot: one block per particle (blocks apart by two blank lines,
// gnuplot's `index`), so that `with lines` joins one particle's samples; rows ordered
// by t then id would join neighbouring particles or, filtered, nothing at all.
void write_comparison_blocks(std::FILE* f, const Comparison& c, const WorldDef& world, std::size_t particles) {
    std::fprintf(f, "# %s; one block per particle\n", comparison_columns);
    for (std::size_t i = 0; i < particles; ++i) {
        if (i > 0) std::fputs("\n\n", f);
        for (std::size_t k = 0; k < c.sim.t.size(); ++k) write_comparison_row(f, c, world, k, i);
    }
}

}  // namespace

void write_comparison_csv(std::FILE* f, const Comparison& c, const WorldDef& world, std::size_t max_particles) {
    std::fprintf(f, "%s\n", comparison_columns);
    for (std::size_t k = 0; k < c.sim.t.size(); ++k) {
        const std::size_t n = std::min(c.sim.samples[k].size(), max_particles);
        for (std::size_t i = 0; i < n; ++i) write_comparison_row(f, c, world, k, i);
    }
}

std::vector<std::string> plot_comparison(const std::string& prefix, const Comparison& c, const Scene& scene,
                                         const std::string& solver_name, int particles) {
    const std::string data = prefix + "-compare.csv";
    const std::size_t n = std::min<std::size_t>(c.particles, std::size_t(std::max(1, particles)));
    {
        std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(data.c_str(), "w"), &std::fclose);
        if (!f) throw std::runtime_error(data + ": cannot write");
        write_comparison_blocks(f.get(), c, scene.world, n);
        if (std::ferror(f.get())) throw std::runtime_error(data + ": write failed");
    }
    std::vector<std::string> files{data};
    std::string name = scene.source;
    if (const std::size_t slash = name.find_last_of('/'); slash != std::string::npos) name = name.substr(slash + 1);
    for (const char* fmt : {"png", "svg"}) {
        run_gnuplot(reports_source_dir() + "/compare.gp",
                    {{"data", gp_string(data)},
                     {"particles", std::to_string(n)},
                     {"ref_error", format_number(std::max(10.0 * c.estimate.max_position_error, 1e-300))},
                     {"title", gp_string(name + ": " + to_string(scene.run.integrator) + ", dt " +
                                         format_number(scene.run.dt) + " s, " + to_string(scene.run.scalar) +
                                         ", against " + solver_name)},
                     {"out", gp_string(prefix)},
                     {"fmt", gp_string(fmt)}});
        files.push_back(prefix + "." + fmt);
    }
    return files;
}

}  // namespace eulerlab
