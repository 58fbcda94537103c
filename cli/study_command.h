#pragma once

#include <CLI/CLI.hpp>

namespace eulerlab::cli {

// `eulerlab study NAME [--quick] [--out DIR]` and `eulerlab check THRESHOLDS RESULTS_DIR`.
void register_study_commands(CLI::App& app, int& exit_code);

}  // namespace eulerlab::cli
