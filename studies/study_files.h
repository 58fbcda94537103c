// Small file helpers the studies share: CSV tables, copies of the gnuplot scripts they
// ran, and one plot in both formats (PNG for pages, SVG for print).
#pragma once

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "sim/csv.h"
#include "studies/gnuplot.h"
#include "studies/study.h"

namespace eulerlab::study_files {

struct FileCloser {
    void operator()(std::FILE* f) const { if (f) std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// Opens ctx.out_dir/name for writing and lists it in the summary's files.
inline File open_table(const StudyContext& ctx, StudySummary& s, const std::string& name) {
    const std::string path = ctx.out_dir + "/" + name;
    File f(std::fopen(path.c_str(), "w"));
    if (!f) throw std::runtime_error(path + ": cannot write");
    s.files.push_back(name);
    return f;
}

inline std::string table_path(const StudyContext& ctx, const std::string& name) { return ctx.out_dir + "/" + name; }

// Shortest round-trip text of a number ("nan", "inf" as gnuplot reads them).
inline std::string num(double v) { return format_number(v); }

// Copies reports/SCRIPT into the study folder (once) and runs it for png and svg with
// the given variables plus out (ctx.out_dir/BASE) and fmt (at the end of the study when
// ctx.plots queues them); the PNG joins the summary's plots, in the order drawn.
inline void plot(const StudyContext& ctx, StudySummary& s, const std::string& script, const std::string& base,
                 GnuplotVars vars) {
    const std::string src = reports_source_dir() + "/" + script;
    const std::string copy = ctx.out_dir + "/" + script;
    if (std::find(s.files.begin(), s.files.end(), script) == s.files.end()) {
        std::filesystem::copy_file(src, copy, std::filesystem::copy_options::overwrite_existing);
        s.files.push_back(script);
    }
    vars.emplace_back("out", gp_string(ctx.out_dir + "/" + base));
    for (const char* fmt : {"png", "svg"}) {
        GnuplotVars v = vars;
        v.emplace_back("fmt", gp_string(fmt));
        if (ctx.plots) ctx.plots->push_back({src, std::move(v)});
        else run_gnuplot(src, v);
        s.files.push_back(base + "." + fmt);
    }
    s.plots.push_back(base + ".png");
}

}  // namespace eulerlab::study_files
