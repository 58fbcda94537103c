#include "cli/study_command.h"

#include <filesystem>
#include <memory>
#include <optional>

#include "cli/cli_common.h"
#include "cli/output_files.h"
#include "cli/sweep_options.h"
#include "studies/junit.h"
#include "studies/study.h"
#include "studies/thresholds.h"

namespace eulerlab::cli {

namespace {

struct StudyArgs {
    std::string name;
    bool quick = false;
    std::string out = "results";
    std::uint64_t seed = 1;
    SweepArgs sweep;
};

struct CheckArgs {
    std::string thresholds, results, junit;
};

// Every problem of the thresholds file or the results, each on its own line naming the
// file at fault; nothing is checked and nothing written (exit 2).
CommandError bad_check_input(const ThresholdFileError& e, const CheckArgs& a) {
    for (std::size_t i = 0; i + 1 < e.messages.size(); ++i) std::fprintf(stderr, "eulerlab: %s\n", e.messages[i].c_str());
    return CommandError(exit_usage, e.messages.back() + (e.messages.size() > 1 ? "\ncheck: " +
                                    std::to_string(e.messages.size()) + " problems with " + a.thresholds +
                                    " against " + a.results + "; nothing checked" : ""));
}

int run_check(const CheckArgs& a) {
    std::error_code ec;
    if (!a.junit.empty() && a.junit != "-" && std::filesystem::equivalent(a.junit, a.thresholds, ec))
        throw CommandError(exit_usage, "--junit " + a.junit + ": is the thresholds file itself");
    std::vector<ThresholdResult> results;
    try {
        results = check_thresholds(load_thresholds(a.thresholds), a.results);
    } catch (const ThresholdFileError& e) {
        throw bad_check_input(e, a);
    }
    OutputSet outputs;
    std::FILE* junit = outputs.add("--junit", a.junit);
    // With the XML on stdout the listing goes to stderr, so the XML stays well-formed.
    std::FILE* listing = a.junit == "-" ? stderr : stdout;
    std::size_t held = 0;
    for (const ThresholdResult& r : results) {
        if (r.holds) ++held;
        else std::fprintf(listing, "FAIL %s\n", r.message.c_str());
    }
    std::fprintf(listing, "check: %zu of %zu thresholds hold\n", held, results.size());
    if (junit) std::fputs(junit_xml(results, a.thresholds).c_str(), junit);
    outputs.commit();
    return held == results.size() ? exit_ok : exit_failure;
}

std::string study_names() {
    std::string names;
    for (const StudyInfo& s : all_studies()) names += (names.empty() ? "" : ", ") + std::string(s.name);
    return names;
}

}  // namespace

void register_study_commands(CLI::App& app, int& exit_code) {
    auto sa = std::make_shared<StudyArgs>();
    CLI::App* study = app.add_subcommand("study", "one study: CSV + JSON + plots in DIR/NAME");
    study->add_option("NAME", sa->name, "study name")->required();
    study->add_flag("--quick", sa->quick, "quick size (seconds; what CI runs)");
    study->add_option("--out", sa->out, "results directory (default results)")->check(output_directory());
    study->add_option("--seed", sa->seed, "seed of the study's random placements (default 1)");
    add_sweep_options(*study, sa->sweep, true);
    study->callback([sa, &exit_code] {
        const StudyInfo* info = find_study(sa->name);
        if (!info) throw CommandError(exit_usage, "unknown study '" + sa->name + "' (studies: " + study_names() + ")");
        if (const std::optional<ShardSpec> shard = apply_sweep_options(sa->sweep)) {
            const std::string path = run_study_shard(*info, sa->quick, sa->out, sa->seed, *shard);
            std::fprintf(stderr, "study %s: shard %d/%d written to %s (merge with: eulerlab merge DIR...)\n",
                         info->name, shard->index, shard->count, path.c_str());
            exit_code = exit_ok;
            return;
        }
        const StudySummary s = run_study(*info, sa->quick, sa->out, sa->seed);
        for (const Figure& f : s.figures)
            std::printf("%s.%s = %.6g %s\n", s.study.c_str(), f.name.c_str(), f.value, f.unit.c_str());
        exit_code = exit_ok;
    });

    auto ca = std::make_shared<CheckArgs>();
    CLI::App* check = app.add_subcommand("check", "compare study summaries to thresholds");
    check->add_option("THRESHOLDS", ca->thresholds, "thresholds file (TOML)")->required();
    check->add_option("RESULTS_DIR", ca->results, "folder holding STUDY/summary.json")->required();
    check->add_option("--junit", ca->junit, "also write JUnit XML: one testcase per threshold ('-' for stdout)");
    check->callback([ca, &exit_code] { exit_code = run_check(*ca); });
}

}  // namespace eulerlab::cli
