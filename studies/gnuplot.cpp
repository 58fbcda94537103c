#include "studies/gnuplot.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <sys/wait.h>

#include "studies/sweep.h"

namespace eulerlab {

std::string gp_string(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'') out += "''";
        else out += c;
    }
    return out + "'";
}

namespace {

// For the shell: single quotes, with ' written as '\''.
std::string shell_quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'') out += "'\\''";
        else out += c;
    }
    return out + "'";
}

std::string assignments_of(const GnuplotVars& vars) {
    std::string assignments;
    for (const auto& [name, value] : vars) assignments += name + "=" + value + ";";
    return assignments;
}

int run_command(const std::string& cmd) {
    const int status = std::system(cmd.c_str());
    if (status == 0) return 0;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

void run_gnuplot(const std::string& script, const GnuplotVars& vars) {
    const std::string cmd = "gnuplot -e " + shell_quote(assignments_of(vars)) + " " + shell_quote(script);
    if (const int code = run_command(cmd); code != 0)
        throw std::runtime_error("gnuplot failed (status " + std::to_string(code) + ") on " + script);
}

namespace {

bool draws_png(const GnuplotJob& job) {
    for (const auto& [name, value] : job.vars)
        if (name == "fmt") return value == gp_string("png");
    return false;
}

}  // namespace

void run_gnuplot_jobs(const std::vector<GnuplotJob>& jobs) {
    // PNG plots share processes: the cairo terminal's start (fonts) is most of a small
    // plot's time. The SVG terminal starts fast but is not the same after a plot in the
    // same process (its first stroke colour), so each SVG plot has a process of its own.
    std::vector<std::vector<const GnuplotJob*>> batches(static_cast<std::size_t>(worker_threads()));
    std::size_t next = 0;
    for (const GnuplotJob& j : jobs)
        if (draws_png(j)) batches[next++ % batches.size()].push_back(&j);
    for (const GnuplotJob& j : jobs)
        if (!draws_png(j)) batches.push_back({&j});
    parallel_for(batches.size(), [&](std::size_t b) {
        if (batches[b].empty()) return;
        // `reset session` takes the rest of its line: a command of its own.
        std::string cmd = "gnuplot";
        for (const GnuplotJob* j : batches[b])
            cmd += std::string(j == batches[b].front() ? "" : " -e 'reset session'") + " -e " +
                   shell_quote(assignments_of(j->vars)) + " " + shell_quote(j->script);
        if (run_command(cmd) == 0) return;
        for (const GnuplotJob* j : batches[b]) run_gnuplot(j->script, j->vars);
        throw std::runtime_error("gnuplot failed on a batch of plots that each drew alone");
    });
}

std::string reports_source_dir() {
    if (const char* e = std::getenv("EULERLAB_REPORTS_DIR")) return e;
    return EULERLAB_REPORTS_DIR;
}

std::string scenes_source_dir() {
    if (const char* e = std::getenv("EULERLAB_SCENES_DIR")) return e;
    return EULERLAB_SCENES_DIR;
}

}  // namespace eulerlab
