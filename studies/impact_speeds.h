// Impacts split by approach speed, for the report's comparison of impact counts. Slow
// contacts are where the book's scheme and the reference count different things: under
// the book's one-step force a particle resting on a surface touches it again every few
// steps at about g·dt, while the reference's exact impulses run the Zeno sequence of
// ever smaller bounces down to its rest speed (sim/rest_rule.h). The report splits at
// 2 g·dt, a bounce lasting at least four of the book's steps.
#pragma once

#include <cstddef>

#include "sim/events.h"

namespace eulerlab {

struct ImpactSpeedCounts {
    std::size_t slow = 0;   // ground and obstacle impacts with |vn_in| < threshold
    std::size_t fast = 0;   // the others (wrap events are not impacts)
};

ImpactSpeedCounts count_impacts_by_speed(const EventLog& events, double threshold);

}  // namespace eulerlab
