#pragma once

#include <CLI/CLI.hpp>

namespace eulerlab::cli {

// `eulerlab bench SCENE`: the literal port against the fast path on the same plan, in
// million particle-steps per second, their ratio, and whether the final states agree.
void register_bench_command(CLI::App& app, int& exit_code);

}  // namespace eulerlab::cli
