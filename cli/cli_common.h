// What the subcommands share: scene options, loading with overrides, exit codes.
#pragma once

#include <cstdio>
#include <optional>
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

// Options that run, reference and compare share (CONTRACT.md). An option that was not
// given is empty; one that was given is validated like the scene key it sets, so that
// `--dt 0` or `--integrator ''` is an error, never "use the scene's".
struct SceneOptions {
    std::string scene_path;
    std::vector<std::string> sets;    // --set KEY=VALUE
    std::optional<std::string> integrator, collisions, response, scalar;
    std::optional<double> dt, t_end;
    std::optional<double> sample_dt;  // unset: every step
    std::optional<int> threads;       // unset: the scene's run.threads
    bool force = false;               // --force: run past the memory and disk estimates
};

void add_scene_options(CLI::App& cmd, SceneOptions& o, bool simulator_options);

// Loads and validates the scene with the options applied as overrides; throws
// CommandError(exit_usage) with the FILE:LINE:COL message on bad input (the option's
// name when an option is at fault).
Scene load_scene(const SceneOptions& o);

// The exit-3 error of a run that went unstable: particle, time, state, likely cause.
CommandError unstable_run(const Scene& scene, const Instability& u);

// Checks an --out DIR before any work (exit 2 with the reason): a path that exists must be
// a directory, or a symbolic link to one; a path to be made must have a directory as its
// nearest existing ancestor. A regular file, a device or a dangling link is refused rather
// than written through or replaced.
CLI::Validator output_directory();

// Steps between samples for --sample-dt: finite, > 0, at most t_end, a whole multiple of dt.
long long steps_per_sample(const Scene& scene, const std::optional<double>& sample_dt);

}  // namespace eulerlab::cli
