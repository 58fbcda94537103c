#pragma once

#include <CLI/CLI.hpp>

namespace eulerlab::cli {

// `eulerlab merge DIR... [--out DIR]`: joins the shard records that `study --shard` and
// `tune --shard` wrote into the results of one unsharded run.
void register_merge_command(CLI::App& app, int& exit_code);

}  // namespace eulerlab::cli
