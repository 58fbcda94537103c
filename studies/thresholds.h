// Regression thresholds: bounds on study figures, held in a TOML file and checked
// against the summary.json files of a results folder (`eulerlab check`).
//
//   [[threshold]]
//   study = "tunnelling"
//   figure = "swept_tunnel_fraction"
//   max = 0.0                 # and/or min = ...
//   why = "measured 0 at quick size; swept collisions must never tunnel"
//
// A file that checks nothing is refused, so a gate cannot pass vacuously: no entries, a
// single-bracket [threshold] table, a threshold without bounds. A threshold names
// RESULTS_DIR/STUDY/summary.json, a study's summary or compare's `--summary` (figures
// found as summary_file.h describes); a study or figure missing from the results is an
// error at the entry's FILE:LINE:COL, never a silent pass.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace eulerlab {

struct Threshold {
    std::string study, figure;
    std::optional<double> min, max;
    std::string why;              // the measurement and margin it was set from
    std::string file;             // the thresholds file
    int line = 0;                 // of the [[threshold]] entry
    std::string where;            // FILE:LINE:COL of the entry, for messages
    std::string study_where, figure_where;   // FILE:LINE:COL of the two values
};

// Every problem found, each "FILE:LINE:COL: message" (or "FILE: message" when the file as
// a whole is at fault); what() joins them with newlines.
struct ThresholdFileError : std::runtime_error {
    explicit ThresholdFileError(std::vector<std::string> messages_);
    std::vector<std::string> messages;
};

std::vector<Threshold> load_thresholds(const std::string& path);

// The same for a thresholds file already in memory; path names it in messages.
std::vector<Threshold> parse_thresholds(const std::string& text, const std::string& path);

struct ThresholdResult {
    Threshold threshold;
    std::string summary;           // the summary file the figure was read from
    std::optional<double> value;   // nullopt: the figure is null (written so when not finite)
    bool holds = false;
    std::string message;           // "study.figure = VALUE ..." with the bounds and the why
};

// One result per threshold, in file order. Throws ThresholdFileError when a summary
// cannot be read or lacks the study or figure a threshold names, or when a figure is
// not a number (nor null).
std::vector<ThresholdResult> check_thresholds(const std::vector<Threshold>& thresholds,
                                              const std::string& results_dir);

// "[min, max]", ">= min" or "<= max".
std::string bounds_text(const Threshold& th);

// The shortest text that reads back to the same double.
std::string number_text(double v);

}  // namespace eulerlab
