#pragma once

#include <CLI/CLI.hpp>

namespace eulerlab::cli {

// `eulerlab reference SCENE [options]`: the same scene integrated by the reference solver.
// `eulerlab compare SCENE [options]`: simulator and reference side by side.
void register_reference_commands(CLI::App& app, int& exit_code);

}  // namespace eulerlab::cli
