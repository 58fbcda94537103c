// What the subcommands share: scene options, loading with overrides, exit codes, and
// output files that appear only when a command succeeds.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sim/scene.h"
#include "sim/stability.h"

namespace eulerlab::cli {

enum ExitCode { exit_ok = 0, exit_failure = 1, exit_usage = 2, exit_unstable = 3 };

// An error with its exit status; main prints what() to stderr.
struct CommandError : std::runtime_error {
    CommandError(ExitCode c, const std::string& what) : std::runtime_error(what), code(c) {}
    ExitCode code;
};

// Options that run, reference and compare share (CONTRACT.md).
struct SceneOptions {
    std::string scene_path;
    std::vector<std::string> sets;    // --set KEY=VALUE
    std::string integrator, collisions, response, scalar;
    double dt = 0.0, t_end = 0.0;     // 0: the scene's
    double sample_dt = 0.0;           // 0: every step
    int threads = 0;                  // 0: the scene's run.threads
};

void add_scene_options(CLI::App& cmd, SceneOptions& o, bool simulator_options);

// Loads and validates the scene with the options applied as overrides; throws
// CommandError(exit_usage) with the FILE:LINE:COL message on bad input.
Scene load_scene(const SceneOptions& o);

// The exit-3 error of a run that went unstable: particle, time, state, likely cause.
CommandError unstable_run(const Scene& scene, const Instability& u);

// Steps between samples for --sample-dt, validated against dt.
long long steps_per_sample(const Scene& scene, double sample_dt);

// A file written under a temporary name and renamed into place by commit(); destroyed
// without commit() it is removed, so a failed command leaves nothing half-written.
// "-" writes to stdout.
class OutputFile {
public:
    explicit OutputFile(std::string path);
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;
    ~OutputFile();
    std::FILE* get() const { return f_; }
    void commit();

private:
    std::string path_, tmp_;
    std::FILE* f_ = nullptr;
    bool committed_ = false;
};

}  // namespace eulerlab::cli
