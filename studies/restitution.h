// Study 4 (DESIGN.md §4): restitution as the simulator realises it: rebound/approach
// ratio against nominal e for the ground and obstacles, both responses, against dt and
// the phase of the impact; bounce heights, time to rest, resting contact, and energy at
// e = 1 over hundreds of bounces.
#pragma once

#include "studies/study.h"

namespace eulerlab {

StudySummary run_restitution_study(const StudyContext& ctx);

}  // namespace eulerlab
