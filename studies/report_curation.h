// The few figures of each study that carry its findings, shown as the study's table in
// the report text; every figure of a study is listed on its appendix page.
#pragma once

#include <string>
#include <vector>

namespace eulerlab {

// Figure names in display order; empty for a study with no curated table. The report
// refuses a name its study did not measure, so a renamed figure cannot silently drop out.
const std::vector<std::string>& key_figures(const std::string& study);

}  // namespace eulerlab
