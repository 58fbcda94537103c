// Reading the JSON summary that `eulerlab check` holds thresholds against: a study's
// DIR/NAME/summary.json or the `--summary` of compare (CONTRACT.md).
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "studies/regular_file.h"

namespace eulerlab {

// Summaries are a few levels deep; the limit is far above that and far below the depth
// at which nlohmann's recursive copy and destruction exhaust the stack.
constexpr int max_summary_depth = 64;

// The summary at path, a JSON object. Throws InputFileError naming the file, with
// "PATH:LINE:COL: message" when the text is at fault (bad JSON, nesting deeper than
// max_summary_depth, not an object).
nlohmann::json read_summary(const std::string& path);

// The same for a summary already in memory; path names it in messages.
nlohmann::json parse_summary(const std::string& text, const std::string& path);

// The figure named `figure` in a summary: a member of its `figures` object when it has
// one (a study summary), else a member of the summary itself (compare's summary). A name
// with dots that is not a member addresses nested objects: `raw_errors.max_position_error`.
// nullptr when there is no such figure.
const nlohmann::json* find_figure(const nlohmann::json& summary, const std::string& figure);

}  // namespace eulerlab
