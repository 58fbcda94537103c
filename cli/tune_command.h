#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "studies/sweep.h"

namespace eulerlab::cli {

// `eulerlab tune SCENE --tolerance METRES`: the cheapest integrator, dt and collision
// mode that stay stable, do not tunnel and meet the tolerance, with the cost.
void register_tune_command(CLI::App& app, int& exit_code);

// The tune of a complete, checked set of shard records (check_shard_set): the table on
// stdout and OUT/tune/tune.json, as `eulerlab tune ... --json` prints and writes them.
void merge_tune(const std::vector<ShardRecord>& shards, const std::string& out);

}  // namespace eulerlab::cli
