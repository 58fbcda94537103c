// JUnit XML of a threshold check, the report format GitLab, Jenkins and GitHub read:
// one testcase per threshold, named STUDY.FIGURE, failing with the measured value, the
// bounds and the threshold's why.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "studies/thresholds.h"

namespace eulerlab {

std::string junit_xml(const std::vector<ThresholdResult>& results, const std::string& thresholds_path);

// Text safe in XML 1.0 content and attribute values: the five markup characters as
// entities, tab, newline and carriage return as character references (attribute
// normalisation would turn them into spaces), and what XML cannot hold at all (other
// control characters, bytes that are not UTF-8, surrogates, U+FFFE/U+FFFF) as U+FFFD.
std::string xml_escaped(std::string_view s);

}  // namespace eulerlab
