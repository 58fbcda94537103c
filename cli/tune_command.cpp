#include "cli/tune_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/cli_common.h"
#include "cli/output_files.h"
#include "cli/sweep_options.h"
#include "studies/archive.h"
#include "studies/sweep.h"
#include "studies/tune.h"

namespace eulerlab::cli {

// Beside SceneOptions (found by argument-dependent lookup).
template <class A>
void fields(A& a, SceneOptions& o) {
    a(o.scene_path, o.sets, o.integrator, o.collisions, o.response, o.scalar, o.dt, o.t_end, o.sample_dt, o.threads,
      o.force);
}

namespace {

struct TuneArgs {
    SceneOptions scene;
    double tolerance = 0.0;   // m
    int particles = 0;        // 0: automatic (all, or the first 100 of a large scene)
    double miss = 0.01;       // share of uniformly spread passes discrete collisions may miss
    std::string json;
    std::vector<std::string> integrators;  // empty: all
    bool no_swept = false, no_split = false, whole_ladder = false, both_scalars = false;
    SweepArgs sweep;
    std::string out = "results";   // --shard: where the shard's record goes
};


// What every shard of one tune must share: the options that change what is measured
// (not --threads, --shard, --out or --json).
template <class A>
void fields(A& a, TuneArgs& t) {
    a(t.scene, t.tolerance, t.particles, t.miss, t.integrators, t.no_swept, t.no_split, t.whole_ladder, t.both_scalars);
}

std::string file_text(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream all;
    all << f.rdbuf();
    return all.str();
}

// FNV-1a, 64 bits: a digest of the options and of the scene file, so that shards of
// another scene, or of the same file since edited, are told apart.
std::string digest(const std::string& bytes) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    char b[17];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
    return b;
}

std::string identity_of(const TuneArgs& a) {
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", a.tolerance);
    return "tolerance " + std::string(b) + " m on " + a.scene.scene_path + " (options and scene file " +
           digest(archive::to_bytes(a) + file_text(a.scene.scene_path)) + ")";
}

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

TuneSweep run_sweep(const Scene& scene, const TuneArgs& a, Sweep& sweep) {
    TuneOptions opt = options_of(a);
    opt.sweep = &sweep;
    // The budget for the user's scene, before the ladder is swept.
    if (a.json != "-")
        opt.on_budget = [](const TuneSweep& sw) {
            std::fputs(budget_text(sw.budget).c_str(), stdout);
            std::fputs("\n", stdout);
            std::fflush(stdout);
        };
    try {
        return sweep_scene(scene, {a.tolerance}, opt);
    } catch (const TuneRefused& e) {
        throw CommandError(exit_usage, scene.source + ": " + e.what());
    } catch (const ReferenceFailure& e) {
        throw CommandError(exit_failure, scene.source + ": the reference failed: " + e.what());
    }
}

// The table (unless the JSON goes to stdout) and the JSON of a whole sweep.
void tune_and_print(const Scene& scene, const TuneArgs& a, Sweep& sweep) {
    OutputSet outputs;
    std::FILE* out = outputs.add("--json", a.json);
    const TuneResult r = evaluate_sweep(run_sweep(scene, a, sweep), a.tolerance);
    if (a.json != "-") {
        std::fputs(tune_table_text(r).c_str(), stdout);
        // Float rounding is often the floor of these scenes: say how to look past it.
        if (!r.recommended && r.sweep.scalars.size() == 1 && stored_as_float(r.sweep.scalars[0]))
            std::puts("(the scene computes in float; --both-scalars or --set run.scalar=double tries double)");
    }
    if (out) {
        std::fputs((to_json(r).dump(2) + "\n").c_str(), out);
        outputs.commit();
    }
}

void tune_shard(const Scene& scene, const TuneArgs& a, ShardSpec shard) {
    if (!a.json.empty()) throw CommandError(exit_usage, "--json: a shard writes no table; eulerlab merge does");
    const std::string path = a.out + "/tune/" + shard_file_name(shard);
    Sweep sweep = Sweep::sharded(shard);
    run_sweep(scene, a, sweep);
    ShardRecord& r = sweep.record();
    r.kind = "tune";
    r.name = a.scene.scene_path;
    r.identity = identity_of(a);
    r.setup = archive::to_bytes(a);
    write_shard_record(r, path);
    std::fprintf(stderr, "tune: shard %d/%d written to %s (merge with: eulerlab merge DIR...)\n", shard.index,
                 shard.count, path.c_str());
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
    cmd->add_option("--out", args->out, "with --shard: results directory, the record goes to DIR/tune/ (default results)")
        ->check(output_directory());
    add_sweep_options(*cmd, args->sweep, true);
    cmd->callback([args, &exit_code] {
        check_args(*args);
        const std::optional<ShardSpec> shard = apply_sweep_options(args->sweep);
        const Scene scene = load_scene(args->scene);
        Sweep sweep;
        if (shard) tune_shard(scene, *args, *shard);
        else tune_and_print(scene, *args, sweep);
        exit_code = exit_ok;  // also when nothing meets the tolerance: the table says so
    });
}

void merge_tune(const std::vector<ShardRecord>& shards, const std::string& out) {
    TuneArgs a = archive::from_bytes<TuneArgs>(shards.front().setup);
    if (identity_of(a) != shards.front().identity)
        throw CommandError(exit_usage, a.scene.scene_path + ": the scene file has changed since the shards were run");
    const Scene scene = load_scene(a.scene);
    std::filesystem::create_directories(out + "/tune");
    a.json = out + "/tune/tune.json";
    Sweep sweep = Sweep::replay(shards);
    tune_and_print(scene, a, sweep);
}

}  // namespace eulerlab::cli
