#include "cli/sweep_options.h"

#include <stdexcept>

#include "cli/cli_common.h"

namespace eulerlab::cli {

void add_sweep_options(CLI::App& cmd, SweepArgs& a, bool with_shard) {
    cmd.add_option("--threads", a.threads,
                   "worker threads for the independent runs (default 0: the machine's cores); the output is the same "
                   "for any number");
    if (with_shard)
        cmd.add_option("--shard", a.shard,
                       "K/N: run only shard K of N of the runs (run i is in shard i mod N + 1) and write their results "
                       "to DIR/NAME/shard-K-of-N.bin for `eulerlab merge`");
}

std::optional<ShardSpec> apply_sweep_options(const SweepArgs& a) {
    if (a.threads < 0) throw CommandError(exit_usage, "--threads must be >= 0 (0: the machine's cores)");
    std::optional<ShardSpec> shard;
    if (!a.shard.empty()) {
        try {
            shard = parse_shard(a.shard);
        } catch (const std::invalid_argument& e) {
            throw CommandError(exit_usage, e.what());
        }
    }
    set_worker_threads(a.threads);
    return shard;
}

}  // namespace eulerlab::cli
