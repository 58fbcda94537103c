#include "cli/report_command.h"

#include <filesystem>
#include <memory>

#include "cli/cli_common.h"
#include "cli/sweep_options.h"
#include "studies/report.h"

namespace eulerlab::cli {

namespace {

void make_report(const ReportOptions& a) {
    write_report(a);
    std::fprintf(stderr, "report: wrote %s/index.html and %s/README.md\n", a.out.c_str(), a.out.c_str());
}

}  // namespace

void register_report_command(CLI::App& app, int& exit_code) {
    auto args = std::make_shared<ReportOptions>();
    auto sweep = std::make_shared<SweepArgs>();
    CLI::App* cmd = app.add_subcommand("report", "every study and the index page");
    cmd->add_flag("--quick", args->quick, "quick sizes (seconds)");
    cmd->add_option("--out", args->out, "output directory (default reports)")->check(output_directory());
    add_sweep_options(*cmd, *sweep, false);
    cmd->callback([args, sweep, &exit_code] {
        apply_sweep_options(*sweep);
        make_report(*args);
        exit_code = exit_ok;
    });
}

}  // namespace eulerlab::cli
