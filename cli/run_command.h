#pragma once

#include <CLI/CLI.hpp>

namespace eulerlab::cli {

// `eulerlab run SCENE [options]`: simulate with the scene's integrator.
void register_run_command(CLI::App& app, int& exit_code);

}  // namespace eulerlab::cli
