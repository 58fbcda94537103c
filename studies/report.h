// The report: every study, the chapter's frames and the book-against-reference
// comparisons of both presets, gathered into OUT/index.html and OUT/README.md. Every
// number on the pages comes from a summary written by this run.
#pragma once

#include <string>

namespace eulerlab {

struct ReportOptions {
    bool quick = false;          // quick sizes: a minute, for CI and trying things
    std::string out = "reports";
};

void write_report(const ReportOptions& opt);

}  // namespace eulerlab
