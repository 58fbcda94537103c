#include "studies/report.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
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
#include "studies/impact_speeds.h"
#include "studies/perturbed_ensemble.h"
#include "studies/progress.h"
#include "studies/report_captions.h"
#include "studies/report_curation.h"
#include "studies/study.h"
#include "studies/sweep.h"

namespace eulerlab {

namespace {

struct PresetComparison {
    std::string preset;
    std::string plot;            // relative to the report folder
    std::string distribution_plot;
    Comparison c;
    Scene scene;
    ErrorBudget budget;
    PerturbedEnsemble ensemble;  // the reference against itself from starts moved 1e-6 m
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
    plot_distributions(prefix, p.c.distributions,
                       preset + ": book (dt " + format_number(p.scene.run.dt) + " s) against the reference, " +
                           std::to_string(p.c.particles) + " particles");
    p.distribution_plot = "figures/compare-" + preset + "-distribution.png";
    EnsembleOptions eo;
    eo.seed = p.scene.run.seed;
    p.ensemble = perturbed_ensemble(compile_plan<double>(p.scene), p.c.reference.trajectory, ro, eo);
    BudgetOptions bo;
    bo.reference_error = p.c.estimate.max_position_error;
    p.budget = error_budget(p.scene, 1, p.c.reference.trajectory, &p.c.sim, bo);
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen((prefix + "-budget.csv").c_str(), "w"), &std::fclose);
    if (!f) throw std::runtime_error(prefix + "-budget.csv: cannot write");
    write_budget_csv(f.get(), p.budget);
    return p;
}

// Where the book's and the reference's impact counts differ: above and below 2 g·dt
// (a bounce that lasts at least four of the book's steps). Below it the two contact
// models count different things, so the counts there are not compared as bounces.
std::string impact_count_finding(const PresetComparison& pc) {
    const double slow = 2.0 * std::fabs(pc.scene.gravity ? pc.scene.gravity->acceleration.y : 9.8) * pc.scene.run.dt;
    const ImpactSpeedCounts b = count_impacts_by_speed(pc.c.sim.events, slow);
    const ImpactSpeedCounts r = count_impacts_by_speed(pc.c.reference.trajectory.events, slow);
    const auto n = [](std::size_t v) { return std::to_string(v); };
    const double fast_gap = r.fast > 0 ? 100.0 * (double(b.fast) - double(r.fast)) / double(r.fast) : NAN;
    return pc.preset + ": the book's run counts " + n(b.slow + b.fast) + " impacts, the reference " +
           n(r.slow + r.fast) + ". Approaching at 2 g·dt = " + fmt_value(slow) + " m/s or faster they count " +
           n(b.fast) + " and " + n(r.fast) + " (" + fmt_value(fast_gap) + " % apart); slower, " + n(b.slow) +
           " and " + n(r.slow) + ". Below that speed the two contact models count different things: the book's "
           "one-step force leaves a resting particle touching the surface again every few steps at about g·dt, "
           "while the reference's exact impulses run the Zeno sequence of ever smaller bounces down to its rest "
           "speed of 1e-4 m/s.";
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

// A plot with its caption: what it shows, what to look at, and the command that redraws
// it (studies/report_captions.h); in Markdown the caption is the paragraph under the image.
void figure(Page& p, const std::string& src, bool quick) {
    const Caption& c = caption_for(src);
    const std::string redraw = redraw_command(src, quick);
    p.html << "<figure>\n<img src=\"" << html_escape(src) << "\" alt=\"" << html_escape(c.shows)
           << "\" style=\"max-width:100%\">\n<figcaption><b>" << html_escape(src) << ".</b> " << html_escape(c.shows)
           << " <i>Look at:</i> " << html_escape(c.look_at) << " <i>Redraw:</i> <code>" << html_escape(redraw)
           << "</code></figcaption>\n</figure>\n";
    p.md << "![" << src << "](" << src << ")\n\n*" << src << ".* " << c.shows << " *Look at:* " << c.look_at
         << " *Redraw:* `" << redraw << "`\n\n";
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

std::string horizon_cell(const Horizon& h) {
    return horizon_text(h, 0.1) + " / " + horizon_text(h, 0.5) + " / " + horizon_text(h, 0.9);
}

std::string share(double removed) { return std::isnan(removed) ? "n/a" : fmt_value(100.0 * removed) + " %"; }

// Where the error comes from: one of the book's choices switched per row, each row
// against the same reference (studies/budget.h).
void budget_section(Page& p, const std::vector<PresetComparison>& presets) {
    heading(p, 3, "Error budget: which of the book's choices the error comes from", "budget");
    paragraph(p, "Each row switches one choice of the preset and runs it against the same reference trajectory. "
                 "Obstacle scenes are chaotic, so besides the largest error the rows give the median and 90th "
                 "percentile over particles of each particle's largest error, and the predictability horizon: the "
                 "time a particle's error first exceeds 1 m, as its 10th percentile, median and 90th percentile over "
                 "particles ('>T' where particles that never exceed it decide the quantile). 'Removed' is the share of the "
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
                            horizon_cell(row_horizon(pc.budget, r)), r.name == "baseline" ? "" : share(r.removed_median),
                            r.name == "baseline" ? "" : share(r.removed_max)});
        }
        paragraph(p, pc.preset + " (" + std::to_string(pc.budget.particles) + " particles, " +
                         fmt_value(pc.budget.t_end) + " s; table: figures/compare-" + pc.preset + "-budget.csv):");
        table(p,
              {"row", "switch", "max error (m)", "median (m)", "90th percentile (m)", "horizon 10 % / median / 90 % (s)",
               "removed (median)", "removed (max)"},
              rows);
    }
}

// The reference's own sensitivity in one clause.
std::string growth_finding(const PerturbedEnsemble& e) {
    std::string s = "a 1e-6 m change of every start moves the reference's particles by at most " +
                    fmt_value(e.growth_factor) + "x that (median over particles)";
    if (std::isfinite(e.fit.horizon))
        s += ", a growth rate of " + fmt_value(e.fit.rate) + " 1/s that would take " + fmt_value(e.fit.horizon) +
             " s to reach 1 m";
    return s;
}

std::string ks_cell(const KsResult& r) {
    return fmt_value(r.distance) + " (critical " + fmt_value(r.critical_5) + ", p = " + fmt_value(r.p_value) + ")";
}

// What can be compared when single trajectories part: how fast the scene itself
// amplifies a difference, and whether the crowd of particles agrees as a distribution.
void chaos_section(Page& p, const std::vector<PresetComparison>& presets, bool quick) {
    heading(p, 3, "Chaos: the predictability horizon and distribution-level agreement", "chaos");
    paragraph(p, "The horizon is, per particle, the first time its position error exceeds 1 m; the table gives its "
                 "10th percentile, median and 90th percentile over particles ('>T' where particles that never "
                 "exceed it decide the quantile, T the run's end). To see how much of it the scene's chaos allows, the reference was "
                 "integrated again from every start moved by 1e-6 m (directions from the scene's seeded generator): "
                 "the growth rate is the least-squares slope of the log of the median separation over particles "
                 "against time, from the first sample at 1.25 times the perturbation to the first at half its largest "
                 "value (or 1 m, whichever comes first; to the end if it is still growing there), and ln(1 m / 1e-6 m) divided by it is the horizon that "
                 "growth alone would give. The distributions compare each particle's final x and its number of "
                 "impacts, book against reference, by the two-sample Kolmogorov-Smirnov distance D (the samples "
                 "differ at 5 % when D exceeds the critical value; for the integer impact counts the p-value is "
                 "conservative). Impacts are counted twice: all of them, and only those approaching at 2 g dt or "
                 "faster (a bounce lasting at least 4 of the book's steps): below that the book's one-step force "
                 "leaves a resting particle jittering at about g dt, and the reference's exact impulses run the "
                 "Zeno sequence of ever smaller bounces down to 1e-4 m/s. Redraw with `eulerlab compare "
                 "scenes/PRESET.toml --growth --dist-plot PREFIX`.");
    std::vector<std::vector<std::string>> rows;
    for (const PresetComparison& pc : presets) {
        const Horizon& hb = pc.c.horizon;
        const Horizon& he = pc.ensemble.horizon;
        const GrowthFit& g = pc.ensemble.fit;
        const DistributionAgreement& d = pc.c.distributions;
        const std::string rate = std::isfinite(g.rate) ? fmt_value(g.rate) + " ± " + fmt_value(g.rate_se) + " (" +
                                                             fmt_value(g.t_begin) + "-" + fmt_value(g.t_end) + " s, " +
                                                             std::to_string(g.points) + " samples)"
                                                       : "none (no growth range)";
        rows.push_back({pc.preset,
                        horizon_cell(hb), horizon_cell(he),
                        fmt_value(pc.ensemble.growth_factor) + " (at " + fmt_value(pc.ensemble.growth_factor_time) +
                            " s)",
                        rate, fmt_value(g.horizon),
                        ks_cell(d.final_x), ks_cell(d.impacts), ks_cell(d.fast_impacts)});
    }
    table(p,
          {"preset", "book's horizon 10 % / median / 90 % (s)", "perturbed reference's horizon (s)",
           "largest median separation / 1e-6 m", "growth rate (1/s)", "ln(1 m / 1e-6 m) / rate (s)", "final x: KS D", "impacts: KS D",
           "impacts >= 2 g dt: KS D"},
          rows);
    for (const PresetComparison& pc : presets) figure(p, pc.distribution_plot, quick);
}

void comparison_section(Page& p, const std::vector<PresetComparison>& presets, bool quick) {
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
                        horizon_cell(c.horizon),
                        fmt_value(1e6 * c.sim_run.cpu_seconds / double(std::max<std::size_t>(1, c.particles))),
                        fmt_value(1e6 * c.reference.stats.cpu_seconds / double(std::max<std::size_t>(1, c.particles)))});
    }
    table(p,
          {"preset", "particles", "t_end (s)", "max position error (m)", "rms (m)", "final (m)",
           "reference error estimate (m)", "impacts book / reference", "mean first-impact time error (s)",
           "horizon 10 % / median / 90 % (s)",
           "book CPU per particle, µs (measured)", "reference CPU per particle, µs (measured)"},
          rows);
    for (const PresetComparison& pc : presets) figure(p, pc.plot, quick);
    chaos_section(p, presets, quick);
    budget_section(p, presets);
}

std::vector<std::string> figure_row(const Figure& f) { return {f.name, fmt_value(f.value), f.unit, f.doc}; }

const std::vector<std::string> figure_head{"figure", "value", "unit", "meaning"};

// The study's curated table (its key figures) in the report text; every figure goes to
// the study's appendix page.
void study_section(Page& p, const StudyInfo& info, const StudySummary& s, bool quick) {
    heading(p, 2, info.title, info.name);
    if (!s.explanation.empty()) paragraph(p, s.explanation);
    // Curated tables of the study (extra.tables: [{caption, head, rows, note}]).
    if (s.extra.is_object() && s.extra.contains("tables"))
        for (const nlohmann::json& t : s.extra["tables"]) {
            paragraph(p, t.value("caption", ""));
            table(p, t["head"].get<std::vector<std::string>>(), t["rows"].get<std::vector<std::vector<std::string>>>());
            if (t.contains("note")) paragraph(p, t["note"].get<std::string>());
        }
    for (const std::string& plot : s.plots) figure(p, std::string(info.name) + "/" + plot, quick);
    std::vector<std::vector<std::string>> rows;
    for (const std::string& name : key_figures(info.name)) {
        const Figure* f = s.find(name);
        if (!f) throw std::logic_error(std::string(info.name) + ": key figure " + name + " was not measured");
        rows.push_back(figure_row(*f));
    }
    if (!rows.empty()) table(p, figure_head, rows);
    const std::string appendix = std::string(info.name) + "/appendix";
    p.html << "<p>All " << s.figures.size() << " figures of this study: <a href=\"" << appendix
           << ".html\">" << appendix << ".html</a>. Tables and plots: " << info.name
           << "/ (summary.json, CSV, gnuplot scripts, PNG, SVG).</p>\n";
    p.md << "All " << s.figures.size() << " figures of this study: [" << appendix << ".md](" << appendix
         << ".md). Tables and plots: " << info.name << "/ (summary.json, CSV, gnuplot scripts, PNG, SVG).\n\n";
}

const char* page_style();

// GitHub's anchor of a Markdown heading: lower case, spaces to '-', other punctuation dropped.
std::string markdown_anchor(const std::string& heading) {
    std::string out;
    for (unsigned char ch : heading) {
        if (std::isalnum(ch)) out += char(std::tolower(ch));
        else if (ch == ' ' || ch == '-') out += '-';
        else if (ch >= 0x80) out += char(ch);  // UTF-8 letters are kept
    }
    return out;
}

// A list of the page's sections, so that a reader can go straight to one study.
void contents(Page& p, const std::vector<std::pair<const StudyInfo*, StudySummary>>& done) {
    struct Item {
        std::string id, label, heading;
    };
    std::vector<Item> items{{"findings", "Findings", "Findings"},
                            {"frames", "The chapter's simulation", "The chapter's simulation"},
                            {"compare", "Book against reference", "The book's simulator against the reference"},
                            {"chaos", "Chaos and distributions",
                             "Chaos: the predictability horizon and distribution-level agreement"},
                            {"budget", "Error budget", "Error budget: which of the book's choices the error comes from"}};
    for (const auto& [info, s] : done) items.push_back({info->name, info->title, info->title});
    p.html << "<p><b>Contents:</b> ";
    p.md << "**Contents:** ";
    for (std::size_t i = 0; i < items.size(); ++i) {
        const char* sep = i + 1 < items.size() ? " · " : "";
        p.html << "<a href=\"#" << items[i].id << "\">" << html_escape(items[i].label) << "</a>" << sep;
        p.md << "[" << items[i].label << "](#" << markdown_anchor(items[i].heading) << ")" << sep;
    }
    p.html << "</p>\n";
    p.md << "\n\n";
}

void write_pages(const std::string& stem, const std::string& title, const Page& p) {
    std::ofstream html(stem + ".html");
    html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(title)
         << "</title>\n<style>" << page_style() << "</style>\n</head>\n<body>\n" << p.html.str() << "</body>\n</html>\n";
    std::ofstream md(stem + ".md");
    md << p.md.str();
    if (!html || !md) throw std::runtime_error(stem + ": cannot write the report pages");
}

// STUDY/appendix.{html,md}: every figure the study measured, with its meaning.
void write_appendix(const std::string& out, const StudyInfo& info, const StudySummary& s) {
    Page p;
    heading(p, 1, std::string(info.title) + ": every figure");
    p.html << "<p><a href=\"../index.html#" << info.name << "\">Back to the report</a>. Source: "
           << info.name << "/summary.json.</p>\n";
    p.md << "[Back to the report](../README.md). Source: " << info.name << "/summary.json.\n\n";
    std::vector<std::vector<std::string>> rows;
    for (const Figure& f : s.figures) rows.push_back(figure_row(f));
    table(p, figure_head, rows);
    write_pages(out + "/" + info.name + "/appendix", std::string(info.title) + ": every figure", p);
}

const char* page_style() {
    return "body{font-family:sans-serif;max-width:1050px;margin:2em auto;padding:0 1em;line-height:1.45}"
           "table{border-collapse:collapse;margin:1em 0;font-size:90%}"
           "td,th{border:1px solid #ccc;padding:3px 6px;text-align:left;vertical-align:top}"
           "th{background:#f0f0f0}h2{border-bottom:1px solid #ccc;margin-top:2em}"
           "figure{margin:1.5em 0}figcaption{font-size:90%;color:#333;margin-top:.3em}";
}

}  // namespace

void write_report(const ReportOptions& opt) {
    namespace fs = std::filesystem;
    fs::create_directories(opt.out + "/figures");
    const std::string size = opt.quick ? "quick" : "full";

    // The chapter's Figures 8-1 to 8-4: falling, first impacts, bouncing, settled.
    const std::vector<double> times{0.0, 5.0, 8.0, 30.0};
    const std::vector<std::string> preset_names{"book-text", "book-code"};
    std::vector<std::string> frames;
    for (const std::string& preset : preset_names) frames.push_back("figures/" + preset + "-frames.png");
    std::vector<PresetComparison> presets(preset_names.size());
    std::vector<std::pair<const StudyInfo*, StudySummary>> done;
    for (const StudyInfo& info : all_studies()) done.emplace_back(&info, StudySummary{});

    // Every study, comparison and frame is independent of the others: they run at once,
    // each into its own files and slot, on the process's worker threads (studies/sweep.h),
    // the longest first. The page is then written from the slots in report order. (The
    // comparisons' CPU times are their own threads', studies/comparison.h.)
    std::vector<std::function<void()>> tasks;
    for (std::size_t i = done.size(); i-- > 0;)
        tasks.push_back([&, i] { done[i].second = run_study(*done[i].first, opt.quick, opt.out); });
    for (std::size_t i = 0; i < preset_names.size(); ++i)
        tasks.push_back([&, i] { presets[i] = compare_preset(preset_names[i], opt); });
    for (std::size_t i = 0; i < preset_names.size(); ++i) {
        tasks.push_back([&, i] {
            draw_frames(scenes_source_dir() + "/" + preset_names[i] + ".toml", preset_names[i], times,
                        opt.out + "/figures");
        });
    }
    {
        Progress progress("report: studies, comparisons and frames", static_cast<long long>(tasks.size()));
        parallel_for(tasks.size(), [&](std::size_t t) {
            tasks[t]();
            progress.tick();
        });
    }

    Page p;
    heading(p, 1, "eulerlab report (" + size + " size)");
    paragraph(p, "Verification and accuracy studies of the particle simulator of Bourg & Bywalec, Physics for Game "
                 "Developers, chapter 8, against reference solutions of the same model. Written by `eulerlab report" +
                     std::string(opt.quick ? " --quick" : "") + "`; every number below comes from that run.");
    contents(p, done);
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
                              fmt_value(pc.c.estimate.max_position_error) + " m). Its error passes 1 m after " +
                              horizon_text(pc.c.horizon, 0.5) + " s (median over particles); " +
                              growth_finding(pc.ensemble) + "; the final x distributions " +
                              (pc.c.distributions.final_x.distance > pc.c.distributions.final_x.critical_5 ? "differ"
                                                                                                          : "agree") +
                              " (KS D " + fmt_value(pc.c.distributions.final_x.distance) + ", critical " +
                              fmt_value(pc.c.distributions.final_x.critical_5) + ").";
        p.html << "<li><b>Book against reference:</b> " << html_escape(f) << "</li>\n";
        p.md << "- **Book against reference:** " << f << "\n";
        const std::string i = impact_count_finding(pc);
        p.html << "<li><b>Book against reference:</b> " << html_escape(i) << "</li>\n";
        p.md << "- **Book against reference:** " << i << "\n";
    }
    p.html << "</ul>\n";
    p.md << "\n";

    heading(p, 2, "The chapter's simulation", "frames");
    paragraph(p, "Frames of both presets at t = 0, 5, 8 and 30 s, like the chapter's Figures 8-1 to 8-4: the ground "
                 "line, the obstacles and the particles, in world coordinates.");
    for (const std::string& f : frames) figure(p, f, opt.quick);
    comparison_section(p, presets, opt.quick);
    for (const auto& [info, s] : done) {
        study_section(p, *info, s, opt.quick);
        write_appendix(opt.out, *info, s);
    }

    write_pages(opt.out + "/index", "eulerlab report", p);
    // The Markdown page is the folder's README so that it shows when the folder is browsed.
    std::filesystem::rename(opt.out + "/index.md", opt.out + "/README.md");
}

}  // namespace eulerlab
