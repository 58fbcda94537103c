// Suggestions for misspelt names (scene keys, tables, commands, options).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

namespace eulerlab {

// Levenshtein distance: insertions, deletions and substitutions.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to word, if near enough to be a plausible typo: a third of the
// longer name may differ, so "dtt" suggests "dt" but "dt" does not suggest "y".
std::optional<std::string_view> closest(std::string_view word, std::span<const std::string_view> candidates);

}  // namespace eulerlab
