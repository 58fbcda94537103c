#include "cli/tune_command.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "cli/cli_common.h"
#include "cli/output_files.h"
#include "studies/tune.h"

namespace eulerlab::cli {

namespace {

struct TuneArgs {
    SceneOptions scene;
    double tolerance = 0.0;   // m
    int particles = 0;        // 0: automatic (all, or the first 100 of a large scene)
    double miss = 0.01;       // share of uniformly spread passes discrete collisions may miss
    std::string json;
    std::vector<std::string> integrators;  // empty: all
    bool no_swept = false, no_split = false, whole_ladder = false, both_scalars = false;
};

void check_args(const TuneArgs& a) {
    if (!(a.tolerance > 0.0) || !std::isfinite(a.tolerance))
        throw CommandError(exit_usage, "--tolerance must be a positive number of metres");
    if (a.particles < 0) throw CommandError(exit_usage, "--particles must be >= 0 (0: automatic)");
    if (!(a.miss > 0.0) || !(a.miss < 1.0))
        throw CommandError(exit_usage, "--miss must be a fraction strictly between 0 and 1 (default 0.01)");
}

TuneOptions options_of(const TuneArgs& a) {
    TuneOptions opt;
    opt.particles = a.particles;
    opt.swept = !a.no_swept;
    opt.split = !a.no_split;
    opt.whole_ladder = a.whole_ladder;
    opt.miss = a.miss;
    if (a.both_scalars) opt.scalars = {ScalarKind::f32, ScalarKind::f64};
    if (!a.integrators.empty()) opt.integrators.clear();
    for (const std::string& name : a.integrators) {
        const std::optional<IntegratorKind> k = parse_integrator(name);
        if (!k) throw CommandError(exit_usage, "--integrator " + name + ": unknown integrator");
        opt.integrators.push_back(*k);
    }
    return opt;
}

TuneResult run_tune(const Scene& scene, const TuneArgs& a) {
    TuneOptions opt = options_of(a);
    // The budget for the user's scene, before the ladder is swept.
    if (a.json != "-")
        opt.on_budget = [](const TuneSweep& sw) {
            std::fputs(budget_text(sw.budget).c_str(), stdout);
            std::fputs("\n", stdout);
            std::fflush(stdout);
        };
    try {
        return tune_scene(scene, a.tolerance, opt);
    } catch (const TuneRefused& e) {
        throw CommandError(exit_usage, scene.source + ": " + e.what());
    } catch (const ReferenceFailure& e) {
        throw CommandError(exit_failure, scene.source + ": the reference failed: " + e.what());
    }
}

}  // namespace

void register_tune_command(CLI::App& app, int& exit_code) {
    auto args = std::make_shared<TuneArgs>();
    CLI::App* cmd = app.add_subcommand("tune", "recommend integrator and dt for a tolerance, with the cost");
    cmd->add_option("SCENE", args->scene.scene_path, "scene file (TOML)")->required();
    cmd->add_option("--tolerance", args->tolerance, "max position error against the reference, m")->required();
    cmd->add_option("--set", args->scene.sets, "override one scene key, KEY=VALUE (repeatable)");
    cmd->add_option_function<double>("--t-end", [args](const double& v) { args->scene.t_end = v; },
                                     "end time in s (run.t_end)");
    cmd->add_option("--particles", args->particles,
                    "tune on the first N particles (default: all, or the first 100 of a larger scene)");
    cmd->add_option("--integrator", args->integrators, "try only this integrator (repeatable; default: all)");
    cmd->add_option("--miss", args->miss,
                    "share of passes spread uniformly over the impact parameter that discrete collisions may "
                    "miss (default 0.01)");
    cmd->add_flag("--no-swept", args->no_swept, "do not try swept collisions");
    cmd->add_flag("--no-split", args->no_split, "do not try split collisions");
    cmd->add_flag("--both-scalars", args->both_scalars, "try float and double (default: the scene's run.scalar)");
    cmd->add_flag("--whole-ladder", args->whole_ladder, "measure every candidate dt, not only down to the first pass");
    cmd->add_option("--json", args->json, "the table and the recommendation as JSON (- for stdout)");
    cmd->callback([args, &exit_code] {
        check_args(*args);
        const Scene scene = load_scene(args->scene);
        OutputSet outputs;
        std::FILE* out = outputs.add("--json", args->json);
        const TuneResult r = run_tune(scene, *args);
        if (args->json != "-") {
            std::fputs(tune_table_text(r).c_str(), stdout);
            // Float rounding is often the floor of these scenes: say how to look past it.
            if (!r.recommended && r.sweep.scalars.size() == 1 && stored_as_float(r.sweep.scalars[0]))
                std::puts("(the scene computes in float; --both-scalars or --set run.scalar=double tries double)");
        }
        if (out) {
            std::fputs((to_json(r).dump(2) + "\n").c_str(), out);
            outputs.commit();
        }
        exit_code = exit_ok;  // also when nothing meets the tolerance: the table says so
    });
}

}  // namespace eulerlab::cli
