#include "cli/study_command.h"

#include <memory>

#include "cli/cli_common.h"
#include "studies/study.h"
#include "studies/thresholds.h"

namespace eulerlab::cli {

namespace {

struct StudyArgs {
    std::string name;
    bool quick = false;
    std::string out = "results";
    std::uint64_t seed = 1;
};

struct CheckArgs {
    std::string thresholds, results;
};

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
    study->add_option("--out", sa->out, "results directory (default results)");
    study->add_option("--seed", sa->seed, "seed of the study's random placements (default 1)");
    study->callback([sa, &exit_code] {
        const StudyInfo* info = find_study(sa->name);
        if (!info) throw CommandError(exit_usage, "unknown study '" + sa->name + "' (studies: " + study_names() + ")");
        const StudySummary s = run_study(*info, sa->quick, sa->out, sa->seed);
        for (const Figure& f : s.figures)
            std::printf("%s.%s = %.6g %s\n", s.study.c_str(), f.name.c_str(), f.value, f.unit.c_str());
        exit_code = exit_ok;
    });

    auto ca = std::make_shared<CheckArgs>();
    CLI::App* check = app.add_subcommand("check", "compare study summaries to thresholds");
    check->add_option("THRESHOLDS", ca->thresholds, "thresholds file (TOML)")->required();
    check->add_option("RESULTS_DIR", ca->results, "folder holding STUDY/summary.json")->required();
    check->callback([ca, &exit_code] {
        std::vector<Threshold> th;
        try {
            th = load_thresholds(ca->thresholds);
        } catch (const ThresholdFileError& e) {
            throw CommandError(exit_usage, e.what());
        }
        const std::vector<ThresholdViolation> bad = check_thresholds(th, ca->results);
        for (const ThresholdViolation& v : bad) std::printf("FAIL %s\n", v.message.c_str());
        std::printf("check: %zu of %zu thresholds hold\n", th.size() - bad.size(), th.size());
        exit_code = bad.empty() ? exit_ok : exit_failure;
    });
}

}  // namespace eulerlab::cli
