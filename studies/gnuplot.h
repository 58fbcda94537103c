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

struct GnuplotJob {
    std::string script;
    GnuplotVars vars;
};

// Runs every job, as many gnuplot processes at once as the process has worker threads
// (studies/sweep.h). The PNG plots are shared out over one process per worker, each
// drawing its share in turn with `reset session` between them, so that the fonts load
// once per process, not per plot; each SVG plot has its own process. Every file is the
// same as run_gnuplot's. On a failure, the failing job is named (its batch is run again
// job by job to find it).
void run_gnuplot_jobs(const std::vector<GnuplotJob>& jobs);

// reports/ of the source tree (scripts), set at build time; EULERLAB_REPORTS_DIR in the
// environment overrides it.
std::string reports_source_dir();
std::string scenes_source_dir();

}  // namespace eulerlab
