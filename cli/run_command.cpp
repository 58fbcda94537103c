#include "cli/run_command.h"

#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "cli/cli_common.h"
#include "sim/csv.h"
#include "sim/plan.h"
#include "sim/run.h"

namespace eulerlab::cli {

namespace {

struct RunArgs {
    SceneOptions scene;
    std::string output, events, summary;
};

template <class T>
void run_scene(const Scene& scene, const RunArgs& a) {
    const long long every = steps_per_sample(scene, a.scene.sample_dt);
    const Plan<T> plan = compile_plan<T>(scene);
    std::unique_ptr<OutputFile> out, ev, sum;
    if (!a.output.empty()) out = std::make_unique<OutputFile>(a.output);
    if (!a.events.empty()) ev = std::make_unique<OutputFile>(a.events);
    if (!a.summary.empty()) sum = std::make_unique<OutputFile>(a.summary);
    if (out) write_trajectory_header(out->get());
    RunOptions opt;
    opt.steps_per_sample = every;
    opt.record_events = ev != nullptr || sum != nullptr;
    std::FILE* f = out ? out->get() : nullptr;
    const RunOutcome r = run_simulation<T>(plan, opt, [f](double t, const State<T>& s) {
        if (f) write_trajectory_rows(f, t, s);
    });
    if (r.instability) throw unstable_run(scene, *r.instability);
    if (ev) write_events(ev->get(), r.events, scene.run.scalar);
    if (sum) {
        nlohmann::json j;
        j["scene"] = scene.source;
        j["integrator"] = to_string(scene.run.integrator);
        j["dt"] = scene.run.dt;
        j["t_end"] = scene.run.t_end;
        j["scalar"] = to_string(scene.run.scalar);
        j["collisions"] = to_string(scene.run.collisions);
        j["response"] = to_string(plan.response);
        j["particles"] = plan.particle_count();
        j["obstacles"] = plan.obstacles.size();
        j["threads"] = r.threads;
        j["steps"] = r.steps;
        j["substeps"] = r.substeps;
        j["events"] = r.events.size();
        j["sim_seconds"] = r.cpu_seconds;
        const double work = double(plan.particle_count()) * scene.run.t_end;
        j["sim_seconds_per_particle_second"] = work > 0 ? r.cpu_seconds / work : 0.0;
        std::fputs((j.dump(2) + "\n").c_str(), sum->get());
    }
    if (out) out->commit();
    if (ev) ev->commit();
    if (sum) sum->commit();
}

}  // namespace

void register_run_command(CLI::App& app, int& exit_code) {
    auto args = std::make_shared<RunArgs>();
    CLI::App* cmd = app.add_subcommand("run", "simulate with the scene's integrator (or --integrator)");
    add_scene_options(*cmd, args->scene, true);
    cmd->add_option("-o", args->output, "trajectory CSV (t,id,x,y,vx,vy; - for stdout)");
    cmd->add_option("--events", args->events, "impact events CSV (t,id,kind,target,vn_in,vn_out)");
    cmd->add_option("--summary", args->summary, "JSON summary: settings, steps, events, CPU seconds");
    cmd->callback([args, &exit_code] {
        const Scene scene = load_scene(args->scene);
        if (stored_as_float(scene.run.scalar)) run_scene<float>(scene, *args);
        else run_scene<double>(scene, *args);
        exit_code = exit_ok;
    });
}

}  // namespace eulerlab::cli
