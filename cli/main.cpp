// eulerlab: the command line (CONTRACT.md, "Commands").
#include <cstdio>

#include <CLI/CLI.hpp>

#include "cli/bench_command.h"
#include "cli/cli_common.h"
#include "cli/reference_command.h"
#include "cli/report_command.h"
#include "cli/run_command.h"
#include "cli/study_command.h"
#include "cli/tune_command.h"

int main(int argc, char** argv) {
    using namespace eulerlab::cli;
    CLI::App app{"eulerlab: verification and accuracy studies of the particle simulator of "
                 "Bourg & Bywalec, Physics for Game Developers, chapter 8"};
    app.require_subcommand(1);
    int exit_code = exit_ok;
    register_run_command(app, exit_code);
    register_reference_commands(app, exit_code);
    register_report_command(app, exit_code);
    register_study_commands(app, exit_code);
    register_tune_command(app, exit_code);
    register_bench_command(app, exit_code);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);  // prints the usage message
        return exit_usage;
    } catch (const CommandError& e) {
        std::fprintf(stderr, "eulerlab: %s\n", e.what());
        return e.code;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "eulerlab: error: %s\n", e.what());
        return exit_failure;
    }
    return exit_code;
}
