// Restitution study: the Zeno sequence with split contacts. A ball dropped from 10 m
// (gravity only) onto the ground at e = 0.6, dt = 0.01 s: the time at which the bounces
// end (the rest rule of sim/rest_rule.h) against the Zeno time t1 (1 + e)/(1 - e),
// t1 = sqrt(2 h/g), per integrator. Heun and RK4 follow the parabola exactly, so only
// the rest rule's early end (< 2 kRestSpeed/(g (1 - e)) = 5.1e-5 s) is left.
#pragma once

#include "studies/study.h"

namespace eulerlab {

// Figures zeno_rest_time_error_split_<integrator> (s, signed: rest time - Zeno time).
void add_split_zeno_figures(StudySummary& s);

}  // namespace eulerlab
