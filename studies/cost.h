// Study 2 (DESIGN.md §4): what accuracy costs in time. Work-precision diagrams (error
// against CPU time per particle per simulated second) for every integrator and dt and
// for the reference at every tolerance, the Pareto front, and the cost of each effect of
// a book-code-like scene, with the check that an absent effect costs nothing.
#pragma once

#include "studies/study.h"

namespace eulerlab {

StudySummary run_cost_study(const StudyContext& ctx);

}  // namespace eulerlab
