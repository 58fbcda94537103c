// Running gnuplot on a script from reports/ with variables set on the command line.
// Plots are drawn from CSV files only; the simulator never draws.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace eulerlab {

using GnuplotVars = std::vector<std::pair<std::string, std::string>>;

// A gnuplot string literal (single-quoted, quotes doubled).
std::string gp_string(const std::string& s);

// Runs `gnuplot -e "<vars>" script`; throws std::runtime_error with gnuplot's exit
// status if it fails or is missing.
void run_gnuplot(const std::string& script, const GnuplotVars& vars);

// reports/ of the source tree (scripts), set at build time; EULERLAB_REPORTS_DIR in the
// environment overrides it.
std::string reports_source_dir();
std::string scenes_source_dir();

}  // namespace eulerlab
