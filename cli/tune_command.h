#pragma once

#include <CLI/CLI.hpp>

namespace eulerlab::cli {

// `eulerlab tune SCENE --tolerance METRES`: the cheapest integrator, dt and collision
// mode that stay stable, do not tunnel and meet the tolerance, with the cost.
void register_tune_command(CLI::App& app, int& exit_code);

}  // namespace eulerlab::cli
