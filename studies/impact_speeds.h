// Impacts split by approach speed: why the book's run counts more impacts than the
// reference. Under the book's scheme a particle resting or sliding on a surface falls
// g·dt² into it during each step and re-contacts at an approach speed of order g·dt,
// while the reference's particle comes to rest (sim/rest_rule.h) and stops counting;
// counting the impacts above and below g·dt separately shows where the difference is.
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
