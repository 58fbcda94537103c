// Regression thresholds: bounds on study figures, held in a TOML file and checked
// against the summary.json files of a results folder (`eulerlab check`).
//
//   [[threshold]]
//   study = "tunnelling"
//   figure = "swept_tunnel_fraction"
//   max = 0.0                 # and/or min = ...
//   why = "measured 0 at quick size; swept collisions must never tunnel"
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
    std::string where;            // FILE:LINE:COL of the entry, for messages
};

struct ThresholdFileError : std::runtime_error {
    using std::runtime_error::runtime_error;   // what() = "FILE:LINE:COL: message"
};

std::vector<Threshold> load_thresholds(const std::string& path);

struct ThresholdViolation {
    Threshold threshold;
    std::optional<double> value;  // nullopt: the figure or its summary is missing
    std::string message;
};

// Every threshold that does not hold for the summaries under results_dir/STUDY/.
std::vector<ThresholdViolation> check_thresholds(const std::vector<Threshold>& thresholds,
                                                 const std::string& results_dir);

}  // namespace eulerlab
