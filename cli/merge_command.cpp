#include "cli/merge_command.h"

#include <filesystem>
#include <map>
#include <memory>
#include <regex>
#include <stdexcept>

#include "cli/cli_common.h"
#include "cli/tune_command.h"
#include "studies/study.h"
#include "studies/sweep.h"

namespace eulerlab::cli {

namespace {

struct MergeArgs {
    std::vector<std::string> dirs;
    std::string out = "results";
};

struct Group {
    std::vector<ShardRecord> shards;
    std::vector<std::string> paths;
};

bool is_shard_file(const std::filesystem::path& p) {
    static const std::regex name("shard-[0-9]+-of-[0-9]+\\.bin");
    return std::filesystem::is_regular_file(p) && std::regex_match(p.filename().string(), name);
}

// The shard records in DIR/NAME/ (what a shard writes under its --out) or in DIR itself.
std::vector<std::string> shard_files(const std::string& dir) {
    namespace fs = std::filesystem;
    if (!fs::is_directory(dir)) throw CommandError(exit_usage, dir + ": not a directory");
    std::vector<std::string> out;
    auto scan = [&](const fs::path& d) {
        for (const fs::directory_entry& e : fs::directory_iterator(d))
            if (is_shard_file(e.path())) out.push_back(e.path().string());
    };
    scan(dir);
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        if (e.is_directory()) scan(e.path());
    std::sort(out.begin(), out.end());
    if (out.empty()) throw CommandError(exit_usage, dir + ": no shard records (DIR/NAME/shard-K-of-N.bin) in it");
    return out;
}

int merge(const MergeArgs& a) {
    // Everything is read and checked before anything is written.
    std::map<std::pair<std::string, std::string>, Group> groups;
    for (const std::string& dir : a.dirs)
        for (const std::string& path : shard_files(dir)) {
            ShardRecord r;
            try {
                r = read_shard_record(path);
            } catch (const std::exception& e) {
                throw CommandError(exit_usage, e.what());
            }
            Group& g = groups[{r.kind, r.name}];
            g.shards.push_back(std::move(r));
            g.paths.push_back(path);
        }
    for (const auto& [key, g] : groups) {
        if (key.first == "study" && !find_study(key.second))
            throw CommandError(exit_usage, g.paths.front() + ": unknown study '" + key.second + "'");
        if (key.first != "study" && key.first != "tune")
            throw CommandError(exit_usage, g.paths.front() + ": shard of an unknown kind '" + key.first + "'");
        try {
            check_shard_set(g.shards, g.paths);
        } catch (const std::invalid_argument& e) {
            throw CommandError(exit_usage, e.what());
        }
    }
    for (auto& [key, g] : groups) {
        if (key.first == "tune") {
            merge_tune(g.shards, a.out);
            std::fprintf(stderr, "merge: tune of %s from %zu shards into %s/tune\n", key.second.c_str(), g.shards.size(),
                         a.out.c_str());
            continue;
        }
        const StudySummary s = merge_study(*find_study(key.second), std::move(g.shards), a.out);
        for (const Figure& f : s.figures)
            std::printf("%s.%s = %.6g %s\n", s.study.c_str(), f.name.c_str(), f.value, f.unit.c_str());
        std::fprintf(stderr, "merge: study %s from %zu shards into %s/%s\n", key.second.c_str(), g.paths.size(),
                     a.out.c_str(), key.second.c_str());
    }
    return exit_ok;
}

}  // namespace

void register_merge_command(CLI::App& app, int& exit_code) {
    auto args = std::make_shared<MergeArgs>();
    CLI::App* cmd = app.add_subcommand("merge", "join shard results (study or tune --shard K/N) into one run's");
    cmd->add_option("DIR", args->dirs, "the shards' --out directories (or the folders holding shard-K-of-N.bin)")
        ->required();
    cmd->add_option("--out", args->out, "results directory (default results): DIR/NAME as an unsharded run writes it")
        ->check(output_directory());
    cmd->callback([args, &exit_code] { exit_code = merge(*args); });
}

}  // namespace eulerlab::cli
