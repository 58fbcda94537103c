// Study 1 (DESIGN.md §4): stability and convergence. dt swept over three decades for
// every integrator on a drag fall, a free fall and a bouncing drop, errors against the
// reference solver, observed orders over the asymptotic range, the float round-off
// floor, and the measured stability limit of stiff drag (smoke) against the linear
// prediction, beside the stable options (implicit drag, drag-limited substeps).
#pragma once

#include "studies/study.h"

namespace eulerlab {

StudySummary run_stability_study(const StudyContext& ctx);

}  // namespace eulerlab
