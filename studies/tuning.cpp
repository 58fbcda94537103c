#include "studies/tuning.h"

namespace eulerlab {

StudySummary run_tuning_study(const StudyContext&) { return {}; }

}  // namespace eulerlab
