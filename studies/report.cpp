#include "studies/report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "reference/reference.h"
#include "sim/csv.h"
#include "sim/scene_toml.h"
#include "studies/budget.h"
#include "studies/comparison.h"
#include "studies/frames.h"
#include "studies/gnuplot.h"
#include "studies/progress.h"
#include "studies/study.h"

namespace eulerlab {

namespace {

struct PresetComparison {
    std::string preset;
    std::string plot;            // relative to the report folder
    Comparison c;
    Scene scene;
    ErrorBudget budget;
};

std::string html_escape(const std::string& s) {
    std::string out;
    for (char ch : s) {
        switch (ch) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += ch;
        }
    }
    return out;
}

std::string fmt_value(double v) {
    if (std::isnan(v)) return "n/a";
    char b[64];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

// An error of the simulator is a number only when it is at least 10x the reference's
// own error estimate (DESIGN.md §2).
std::string resolved(double err, double ref_err) {
    return err >= 10.0 * ref_err ? fmt_value(err) : "unresolved (< 10x reference error)";
}

PresetComparison compare_preset(const std::string& preset, const ReportOptions& opt) {
    PresetComparison p;
    p.preset = preset;
    p.scene = load_scene_file(scenes_source_dir() + "/" + preset + ".toml");
    p.scene.source = "scenes/" + preset + ".toml";  // no machine paths in the report
    if (opt.quick) {
        p.scene.run.t_end = 10.0;
        if (p.scene.particles) p.scene.particles->count = 100;
    }
    ReferenceOptions ro;  // CVODE Adams, rtol 1e-10, atol 1e-12
    p.c = compare_scene(p.scene, 1, ro);
    if (p.c.sim_run.instability) throw std::runtime_error(preset + ": the book's run went unstable");
    const std::string prefix = opt.out + "/figures/compare-" + preset;
    plot_comparison(prefix, p.c, p.scene, to_string(ro.solver), 4);
    p.plot = "figures/compare-" + preset + ".png";
    BudgetOptions bo;
    bo.reference_error = p.c.estimate.max_position_error;
    p.budget = error_budget(p.scene, 1, p.c.reference.trajectory, &p.c.sim, bo);
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen((prefix + "-budget.csv").c_str(), "w"), &std::fclose);
    if (!f) throw std::runtime_error(prefix + "-budget.csv: cannot write");
    write_budget_csv(f.get(), p.budget);
    return p;
}

struct Page {
    std::ostringstream html, md;
};

void heading(Page& p, int level, const std::string& text, const std::string& id = "") {
    p.html << "<h" << level << (id.empty() ? "" : " id=\"" + id + "\"") << ">" << html_escape(text) << "</h" << level
           << ">\n";
    p.md << std::string(std::size_t(level), '#') << " " << text << "\n\n";
}

void paragraph(Page& p, const std::string& text) {
    p.html << "<p>" << html_escape(text) << "</p>\n";
    p.md << text << "\n\n";
}

void image(Page& p, const std::string& src, const std::string& alt) {
    p.html << "<p><img src=\"" << html_escape(src) << "\" alt=\"" << html_escape(alt)
           << "\" style=\"max-width:100%\"></p>\n";
    p.md << "![" << alt << "](" << src << ")\n\n";
}

void table(Page& p, const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows) {
    p.html << "<table>\n<tr>";
    for (const std::string& h : head) p.html << "<th>" << html_escape(h) << "</th>";
    p.html << "</tr>\n";
    for (const auto& r : rows) {
        p.html << "<tr>";
        for (const std::string& c : r) p.html << "<td>" << html_escape(c) << "</td>";
        p.html << "</tr>\n";
    }
    p.html << "</table>\n";
    p.md << "|";
    for (const std::string& h : head) p.md << " " << h << " |";
    p.md << "\n|";
    for (std::size_t i = 0; i < head.size(); ++i) p.md << "---|";
    p.md << "\n";
    for (const auto& r : rows) {
        p.md << "|";
        for (const std::string& c : r) {
            std::string cell = c;
            for (std::size_t k = 0; (k = cell.find('|', k)) != std::string::npos; k += 2) cell.replace(k, 1, "\\|");
            p.md << " " << cell << " |";
        }
        p.md << "\n";
    }
    p.md << "\n";
}

std::string share(double removed) { return std::isnan(removed) ? "n/a" : fmt_value(100.0 * removed) + " %"; }

// Where the error comes from: one of the book's choices switched per row, each row
// against the same reference (studies/budget.h).
void budget_section(Page& p, const std::vector<PresetComparison>& presets) {
    heading(p, 3, "Error budget: which of the book's choices the error comes from", "budget");
    paragraph(p, "Each row switches one choice of the preset and runs it against the same reference trajectory. "
                 "Obstacle scenes are chaotic, so besides the largest error the rows give the median and 90th "
                 "percentile over particles of each particle's largest error, and the predictability horizon: the "
                 "median over particles of the time its error first exceeds 1 m. 'Removed' is the share of the "
                 "baseline's median (and largest) error that the switch takes away; negative means it made it worse. "
                 "Redraw with `eulerlab compare scenes/PRESET.toml --budget`.");
    for (const PresetComparison& pc : presets) {
        std::vector<std::vector<std::string>> rows;
        for (const BudgetRow& r : pc.budget.rows) {
            if (r.unstable) {
                rows.push_back({r.name, r.change, "unstable", "", "", "", "", ""});
                continue;
            }
            rows.push_back({r.name, r.change, fmt_value(r.max_error), fmt_value(r.median_error), fmt_value(r.p90_error),
                            fmt_value(r.horizon_median), r.name == "baseline" ? "" : share(r.removed_median),
                            r.name == "baseline" ? "" : share(r.removed_max)});
        }
        paragraph(p, pc.preset + " (" + std::to_string(pc.budget.particles) + " particles, " +
                         fmt_value(pc.budget.t_end) + " s; table: figures/compare-" + pc.preset + "-budget.csv):");
        table(p,
              {"row", "switch", "max error (m)", "median (m)", "90th percentile (m)", "horizon, median (s)",
               "removed (median)", "removed (max)"},
              rows);
    }
}

void comparison_section(Page& p, const std::vector<PresetComparison>& presets) {
    heading(p, 2, "The book's simulator against the reference", "compare");
    paragraph(p, "Each preset run with the book's own scheme (semi-implicit Euler, dt = 0.1 s, the published "
                 "program's float/double arithmetic, the one-step impact force) beside the reference solution of the "
                 "same model and contact law (CVODE, rtol 1e-10, exact impact times, contact on the obstacles' "
                 "overlap shell where the scene has one). The reference's own error is estimated by the same run at a "
                 "100x tighter tolerance; an error of the book's run below 10x that estimate would not be reported as "
                 "a number.");
    std::vector<std::vector<std::string>> rows;
    for (const PresetComparison& pc : presets) {
        const Comparison& c = pc.c;
        const double ref_err = c.estimate.max_position_error;
        rows.push_back({pc.preset, std::to_string(c.particles), fmt_value(pc.scene.run.t_end),
                        resolved(c.error.max_position_error, ref_err), resolved(c.error.rms_position_error, ref_err),
                        resolved(c.error.final_position_error, ref_err), fmt_value(ref_err),
                        std::to_string(c.events.impacts_a) + " / " + std::to_string(c.events.impacts_b),
                        fmt_value(c.events.first_impact_time_error_mean),
                        fmt_value(1e6 * c.sim_run.cpu_seconds / double(std::max<std::size_t>(1, c.particles))),
                        fmt_value(1e6 * c.reference.stats.cpu_seconds / double(std::max<std::size_t>(1, c.particles)))});
    }
    table(p,
          {"preset", "particles", "t_end (s)", "max position error (m)", "rms (m)", "final (m)",
           "reference error estimate (m)", "impacts book / reference", "mean first-impact time error (s)",
           "book CPU per particle (µs)", "reference CPU per particle (µs)"},
          rows);
    for (const PresetComparison& pc : presets) image(p, pc.plot, pc.preset + ": book against reference");
    budget_section(p, presets);
}

void study_section(Page& p, const StudyInfo& info, const StudySummary& s) {
    heading(p, 2, info.title, info.name);
    if (!s.explanation.empty()) paragraph(p, s.explanation);
    // Curated tables of the study (extra.tables: [{caption, head, rows, note}]).
    if (s.extra.is_object() && s.extra.contains("tables"))
        for (const nlohmann::json& t : s.extra["tables"]) {
            paragraph(p, t.value("caption", ""));
            table(p, t["head"].get<std::vector<std::string>>(), t["rows"].get<std::vector<std::vector<std::string>>>());
            if (t.contains("note")) paragraph(p, t["note"].get<std::string>());
        }
    for (const std::string& plot : s.plots) image(p, std::string(info.name) + "/" + plot, plot);
    std::vector<std::vector<std::string>> rows;
    for (const Figure& f : s.figures) rows.push_back({f.name, fmt_value(f.value), f.unit, f.doc});
    table(p, {"figure", "value", "unit", "meaning"}, rows);
    paragraph(p, "Tables and plots: " + std::string(info.name) + "/ (summary.json, CSV, gnuplot scripts, PNG, SVG).");
}

const char* page_style() {
    return "body{font-family:sans-serif;max-width:1050px;margin:2em auto;padding:0 1em;line-height:1.45}"
           "table{border-collapse:collapse;margin:1em 0;font-size:90%}"
           "td,th{border:1px solid #ccc;padding:3px 6px;text-align:left;vertical-align:top}"
           "th{background:#f0f0f0}h2{border-bottom:1px solid #ccc;margin-top:2em}";
}

}  // namespace

void write_report(const ReportOptions& opt) {
    namespace fs = std::filesystem;
    fs::create_directories(opt.out + "/figures");
    const std::string size = opt.quick ? "quick" : "full";

    // The chapter's Figures 8-1 to 8-4: falling, first impacts, bouncing, settled.
    const std::vector<double> times{0.0, 5.0, 8.0, 30.0};
    std::vector<std::string> frames;
    for (const char* preset : {"book-text", "book-code"}) {
        draw_frames(scenes_source_dir() + "/" + preset + ".toml", preset, times, opt.out + "/figures");
        frames.push_back(std::string("figures/") + preset + "-frames.png");
    }
    std::vector<PresetComparison> presets;
    for (const char* preset : {"book-text", "book-code"}) presets.push_back(compare_preset(preset, opt));

    std::vector<std::pair<const StudyInfo*, StudySummary>> done;
    {
        Progress progress("report: studies", static_cast<long long>(all_studies().size()));
        for (const StudyInfo& info : all_studies()) {
            done.emplace_back(&info, run_study(info, opt.quick, opt.out));
            progress.tick();
        }
    }

    Page p;
    heading(p, 1, "eulerlab report (" + size + " size)");
    paragraph(p, "Verification and accuracy studies of the particle simulator of Bourg & Bywalec, Physics for Game "
                 "Developers, chapter 8, against reference solutions of the same model. Written by `eulerlab report" +
                     std::string(opt.quick ? " --quick" : "") + "`; every number below comes from that run.");
    heading(p, 2, "Findings", "findings");
    p.html << "<ul>\n";
    for (const auto& [info, s] : done) {
        for (const std::string& f : s.findings) {
            p.html << "<li><b>" << html_escape(info->title) << ":</b> " << html_escape(f) << "</li>\n";
            p.md << "- **" << info->title << ":** " << f << "\n";
        }
    }
    for (const PresetComparison& pc : presets) {
        const std::string f = pc.preset + " at the book's dt: the largest position error against the reference is " +
                              resolved(pc.c.error.max_position_error, pc.c.estimate.max_position_error) +
                              " m over " + fmt_value(pc.scene.run.t_end) + " s (reference error estimate " +
                              fmt_value(pc.c.estimate.max_position_error) + " m).";
        p.html << "<li><b>Book against reference:</b> " << html_escape(f) << "</li>\n";
        p.md << "- **Book against reference:** " << f << "\n";
    }
    p.html << "</ul>\n";
    p.md << "\n";

    heading(p, 2, "The chapter's simulation", "frames");
    paragraph(p, "Frames of both presets at t = 0, 5, 8 and 30 s, like the chapter's Figures 8-1 to 8-4: the ground "
                 "line, the obstacles and the particles, in world coordinates.");
    for (const std::string& f : frames) image(p, f, f);
    comparison_section(p, presets);
    for (const auto& [info, s] : done) study_section(p, *info, s);

    std::ofstream html(opt.out + "/index.html");
    html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>eulerlab report</title>\n"
         << "<style>" << page_style() << "</style>\n</head>\n<body>\n"
         << p.html.str() << "</body>\n</html>\n";
    std::ofstream md(opt.out + "/README.md");
    md << p.md.str();
    if (!html || !md) throw std::runtime_error(opt.out + ": cannot write the report pages");
}

}  // namespace eulerlab
