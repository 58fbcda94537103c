// Study 5 (DESIGN.md §4): tuning. For each book preset and a few tolerances, the cheapest
// integrator, dt and collision mode that stay stable, do not tunnel and meet the
// tolerance against the reference (studies/tune.h), with their cost.
#pragma once

#include "studies/study.h"

namespace eulerlab {

StudySummary run_tuning_study(const StudyContext& ctx);

}  // namespace eulerlab
