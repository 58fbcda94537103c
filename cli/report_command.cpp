#include "cli/report_command.h"

#include <filesystem>
#include <memory>

#include "cli/cli_common.h"
#include "studies/frames.h"
#include "studies/gnuplot.h"

namespace eulerlab::cli {

namespace {

struct ReportArgs {
    bool quick = false;
    std::string out = "reports";
};

void make_report(const ReportArgs& a) {
    std::filesystem::create_directories(a.out + "/figures");
    const std::string scenes = scenes_source_dir();
    // The chapter's Figures 8-1 to 8-4: falling, first impacts, bouncing, settled.
    const std::vector<double> times{0.0, 5.0, 8.0, 30.0};
    for (const char* preset : {"book-text", "book-code"}) {
        const FramesResult r = draw_frames(scenes + "/" + preset + ".toml", preset, times, a.out + "/figures");
        for (const std::string& f : r.files) std::fprintf(stderr, "report: wrote %s\n", f.c_str());
    }
}

}  // namespace

void register_report_command(CLI::App& app, int& exit_code) {
    auto args = std::make_shared<ReportArgs>();
    CLI::App* cmd = app.add_subcommand("report", "every study and the index page");
    cmd->add_flag("--quick", args->quick, "quick sizes (seconds)");
    cmd->add_option("--out", args->out, "output directory (default reports)");
    cmd->callback([args, &exit_code] {
        make_report(*args);
        exit_code = exit_ok;
    });
}

}  // namespace eulerlab::cli
