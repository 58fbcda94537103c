// eulerlab: the command line (CONTRACT.md, "Commands").
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/bench_command.h"
#include "cli/cli_common.h"
#include "cli/merge_command.h"
#include "cli/reference_command.h"
#include "cli/report_command.h"
#include "cli/run_command.h"
#include "cli/study_command.h"
#include "cli/temp_cleanup.h"
#include "cli/tune_command.h"
#include "sim/closest_name.h"

namespace {

using eulerlab::closest;

std::string suggestion(const std::string& word, const std::vector<std::string>& names) {
    const std::vector<std::string_view> views(names.begin(), names.end());
    const auto near = closest(word, views);
    return near ? " (did you mean '" + std::string(*near) + "'?)" : "";
}

// CLI11 reads a misspelt subcommand as a stray argument ("A subcommand is required") and a
// misspelt option as extras ("The following arguments were not expected"): name the word
// the user typed and the nearest one that exists. Empty when nothing is misspelt.
std::string misspelling(CLI::App& app, int argc, char** argv) {
    if (argc < 2 || argv[1][0] == '-') return "";
    std::vector<std::string> commands;
    CLI::App* cmd = nullptr;
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
        commands.push_back(sub->get_name());
        if (sub->get_name() == argv[1]) cmd = sub;
    }
    if (!cmd) {
        std::string list;
        for (const std::string& c : commands) list += (list.empty() ? "" : ", ") + c;
        return "unknown command '" + std::string(argv[1]) + "'" + suggestion(argv[1], commands) + "; commands: " + list;
    }
    std::vector<std::string> options{"--help", "-h"};
    for (const CLI::Option* o : cmd->get_options()) {
        for (const std::string& n : o->get_lnames()) options.push_back("--" + n);
        for (const std::string& n : o->get_snames()) options.push_back("-" + n);
    }
    for (int i = 2; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--") break;
        if (arg.size() < 2 || arg[0] != '-') continue;
        char* end = nullptr;
        std::strtod(arg.c_str(), &end);
        if (end && *end == '\0') continue;  // a negative number, the value of an option
        const std::string name = arg.substr(0, arg.find('='));
        bool known = false;
        for (const std::string& o : options) known = known || o == name;
        if (!known)
            return std::string(argv[1]) + ": unknown option '" + name + "'" + suggestion(name, options) + "; eulerlab " +
                   argv[1] + " --help lists the options";
    }
    return "";
}

}  // namespace

int main(int argc, char** argv) {
    using namespace eulerlab::cli;
    install_temp_cleanup();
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
    register_merge_command(app, exit_code);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        if (const std::string m = misspelling(app, argc, argv); !m.empty()) {
            std::fprintf(stderr, "eulerlab: %s\n", m.c_str());
            return exit_usage;
        }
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
