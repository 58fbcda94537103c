// The options of commands that run sweeps (study, tune, report): --threads and --shard.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "studies/sweep.h"

namespace eulerlab::cli {

struct SweepArgs {
    int threads = 0;        // 0: the machine's cores
    std::string shard;      // "K/N"; empty: every run
};

void add_sweep_options(CLI::App& cmd, SweepArgs& a, bool with_shard);

// Sets the process's worker threads and reads --shard; CommandError(exit_usage) on a bad value.
std::optional<ShardSpec> apply_sweep_options(const SweepArgs& a);

}  // namespace eulerlab::cli
