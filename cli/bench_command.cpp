#include "cli/bench_command.h"

#include <cstdio>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cli/cli_common.h"
#include "cli/output_files.h"
#include "studies/bench.h"

namespace eulerlab::cli {

namespace {

struct BenchArgs {
    std::string scene_path, json;
    std::vector<std::string> sets;
    int particles = 0;   // 0: the scene's particles.count
    int threads = 0;     // 0: the scene's run.threads
    BenchOptions opt;
};

nlohmann::json to_json(const BenchResult& r) {
    nlohmann::json j;
    j["port_mps"] = r.port_mps;
    j["fast_mps"] = r.fast_mps;
    j["ratio"] = r.ratio;
    j["threads"] = r.threads;
    j["identical"] = r.identical;
    j["particles"] = r.particles;
    j["obstacles"] = r.obstacles;
    j["steps"] = r.steps;
    j["scalar"] = r.scalar;
    j["repetitions"] = r.repetitions;
    j["isa"] = r.isa;
    return j;
}

// Returns whether the final states had the same bits.
bool run_bench_command(const BenchArgs& a) {
    SceneOptions so;
    so.scene_path = a.scene_path;
    so.sets = a.sets;
    if (a.threads > 0) so.threads = a.threads;
    if (a.particles > 0) so.sets.push_back("particles.count=" + std::to_string(a.particles));
    const Scene scene = load_scene(so);
    OutputSet outputs;
    std::FILE* json = outputs.add("--json", a.json);
    BenchResult r;
    try {
        r = run_bench(scene, a.opt);
    } catch (const std::invalid_argument& e) {
        throw CommandError(exit_usage, scene.source + ": " + e.what());
    }
    std::printf("bench %s: %zu particles, %zu obstacles, %lld steps, scalar %s; %d repetitions, median wall time\n",
                scene.source.c_str(), r.particles, r.obstacles, r.steps, r.scalar.c_str(), r.repetitions);
    std::printf("  literal port (1 thread)  %10.2f M particle-steps/s\n", r.port_mps);
    std::printf("  fast path (%d thread%s)%*s%10.2f M particle-steps/s\n", r.threads, r.threads == 1 ? "" : "s",
                r.threads == 1 ? 5 : 4, "", r.fast_mps);
    std::printf("  fast path's ISA path     %10s\n", r.isa.c_str());
    std::printf("  ratio                    %10.2f x\n", r.ratio);
    std::printf("  final states             %s\n", r.identical ? "bit-identical" : "DIFFER");
    if (json) std::fputs((to_json(r).dump(2) + "\n").c_str(), json);
    outputs.commit();
    return r.identical;
}

}  // namespace

void register_bench_command(CLI::App& app, int& exit_code) {
    auto a = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand("bench", "literal port of the book's loop vs the fast path, one run");
    cmd->add_option("SCENE", a->scene_path, "scene file (TOML)")->required();
    cmd->add_option("--particles", a->particles, "particles (overrides particles.count)")->check(CLI::PositiveNumber);
    cmd->add_option("--steps", a->opt.steps, "steps of each timed run (default 300)")->check(CLI::PositiveNumber);
    cmd->add_option("--threads", a->threads, "threads of the fast path (run.threads; default the machine's cores)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--repetitions", a->opt.repetitions, "timed runs of each path, alternated (default 5)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--set", a->sets, "override one scene key, KEY=VALUE (repeatable)");
    cmd->add_option("--json", a->json, "JSON of the figures (CONTRACT.md keys)");
    cmd->callback([a, &exit_code] {
        // Different bits are a failed comparison (exit 1), whatever the speed.
        exit_code = run_bench_command(*a) ? exit_ok : exit_failure;
    });
}

}  // namespace eulerlab::cli
