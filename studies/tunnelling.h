// Study 3 (DESIGN.md §4): tunnelling through obstacles, discrete vs swept collisions,
// against the step ratio v·dt/(2R) and the impact parameter, beside the geometric
// prediction of studies/study_geometry.h.
#pragma once

#include "studies/study.h"

namespace eulerlab {

StudySummary run_tunnelling_study(const StudyContext& ctx);

}  // namespace eulerlab
