#include "cli/run_command.h"

#include <memory>

#include <nlohmann/json.hpp>

#include "cli/cli_common.h"
#include "cli/output_files.h"
#include "cli/resource_check.h"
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
    // Every output prepared and every estimate checked before any work.
    OutputSet outputs;
    std::FILE* out = outputs.add("-o", a.output);
    std::FILE* ev = outputs.add("--events", a.events);
    std::FILE* sum = outputs.add("--summary", a.summary);
    check_resources(memory_estimate(scene, every, Command::run),
                    {{out, csv_bytes(scene, every, trajectory_row_bytes(scene.run.scalar)), a.output}}, outputs,
                    a.scene.force);
    const Plan<T> plan = compile_plan<T>(scene);
    if (out) write_trajectory_header(out);
    RunOptions opt;
    opt.steps_per_sample = every;
    opt.record_events = true;  // counted in the closing line
    opt.keep_events = ev != nullptr || sum != nullptr;
    const RunOutcome r = run_simulation<T>(plan, opt, [out](double t, const State<T>& s) {
        if (out) write_trajectory_rows(out, t, s);
    });
    if (r.instability) throw unstable_run(scene, *r.instability);
    if (ev) write_events(ev, r.events, scene.run.scalar);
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
        j["blocks"] = r.blocks;
        j["steps"] = r.steps;
        j["substeps"] = r.substeps;
        j["events"] = r.events.size();
        j["sim_seconds"] = r.cpu_seconds;
        const double work = double(plan.particle_count()) * scene.run.t_end;
        j["sim_seconds_per_particle_second"] = work > 0 ? r.cpu_seconds / work : 0.0;
        std::fputs((j.dump(2) + "\n").c_str(), sum);
    }
    outputs.commit();
    // One line on stderr, so that a run without outputs is not silent.
    std::fprintf(stderr, "run: %lld steps, %lld events, %.3g s CPU; %s\n", r.steps, r.event_count, r.cpu_seconds,
                 outputs.empty() ? "no output asked for (-o, --events, --summary)"
                                 : ("wrote " + outputs.describe()).c_str());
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
