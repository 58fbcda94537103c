#pragma once

#include <CLI/CLI.hpp>

namespace eulerlab::cli {

// `eulerlab report [--quick] [--out DIR]`: every study and the index page.
void register_report_command(CLI::App& app, int& exit_code);

}  // namespace eulerlab::cli
