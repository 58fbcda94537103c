#include "studies/gnuplot.h"

#include <cstdlib>
#include <stdexcept>
#include <sys/wait.h>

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

}  // namespace

void run_gnuplot(const std::string& script, const GnuplotVars& vars) {
    std::string assignments;
    for (const auto& [name, value] : vars) assignments += name + "=" + value + ";";
    const std::string cmd = "gnuplot -e " + shell_quote(assignments) + " " + shell_quote(script);
    const int status = std::system(cmd.c_str());
    if (status != 0) {
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        throw std::runtime_error("gnuplot failed (status " + std::to_string(code) + ") on " + script);
    }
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
