// What every study shares: its context (size, output folder), its summary of named
// figures, and the registry that `eulerlab study` and `eulerlab report` walk.
//
// A study writes into DIR/NAME/: summary.json, the CSV tables behind it, the gnuplot
// scripts it ran (copied from reports/) and their PNG and SVG plots (CONTRACT.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/gnuplot.h"
#include "studies/sweep.h"

namespace eulerlab {

struct StudyContext {
    bool quick = false;          // quick size: seconds, run in CI against thresholds
    std::string out_dir;         // DIR/NAME, created before the study runs
    std::uint64_t seed = 1;      // for every random placement of the study
    // Runs the study's sweeps (studies/sweep.h): in parallel, one shard's share, or
    // replayed from shard records. A study returns right after its sweeps when
    // sweep->partial(): a shard aggregates nothing.
    Sweep* sweep = nullptr;
    // Plots to draw once the study has written its tables (study_files::plot), all
    // together (run_gnuplot_jobs); nullptr: each drawn at once.
    std::vector<GnuplotJob>* plots = nullptr;
};

// One named figure: a number, its unit, and what it means (the key's documentation).
struct Figure {
    std::string name;            // snake_case, stable: thresholds refer to it
    double value = 0.0;
    std::string unit;            // "m", "m/s", "s", "1" (dimensionless), ...
    std::string doc;
};

struct StudySummary {
    std::string study;
    bool quick = false;
    std::vector<Figure> figures;
    std::vector<std::string> files;   // what the study wrote, relative to its folder
    std::vector<std::string> plots;   // PNG plots for the report, relative to its folder, in order
    // Headline facts for the report's findings section: sentences built by the study
    // from its measured numbers (never typed-in figures).
    std::vector<std::string> findings;
    // A few plain sentences for a student of game physics: what was measured, what it
    // shows, what to choose; numbers in it come from the measurement too.
    std::string explanation;
    nlohmann::json extra;             // tables too small for a CSV, notes for the report
    void add(std::string name, double value, std::string unit, std::string doc);
    const Figure* find(const std::string& name) const;
    double value(const std::string& name) const;      // NaN when absent
    std::string text(const std::string& name, int digits = 3) const;  // "%.{digits}g" of value()
};

// summary.json: {"study", "quick", "figures": {name: value}, "units": {name: unit},
// "docs": {name: doc}, "files": [...], "plots": [...], "findings": [...],
// "explanation": "...", "extra": {...}}.
nlohmann::json to_json(const StudySummary& s);
StudySummary summary_from_json(const nlohmann::json& j);
void write_summary(const StudySummary& s, const std::string& path);

using StudyFn = StudySummary (*)(const StudyContext&);

struct StudyInfo {
    const char* name;            // as on the command line
    const char* title;           // for the report
    StudyFn run;
};

// Every study, in report order.
const std::vector<StudyInfo>& all_studies();
const StudyInfo* find_study(const std::string& name);

// Runs one study into out_root/NAME and writes its summary.json.
StudySummary run_study(const StudyInfo& info, bool quick, const std::string& out_root, std::uint64_t seed = 1);

// Runs shard K/N of a study's runs and writes their results to
// out_root/NAME/shard-K-of-N.bin (and nothing else); returns that path.
std::string run_study_shard(const StudyInfo& info, bool quick, const std::string& out_root, std::uint64_t seed,
                            ShardSpec shard);

// The study from the records of all its shards (checked with check_shard_set): the same
// files in out_root/NAME as run_study writes, without running anything.
StudySummary merge_study(const StudyInfo& info, std::vector<ShardRecord> shards, const std::string& out_root);

}  // namespace eulerlab
