#include "studies/impact_speeds.h"

#include <cmath>

namespace eulerlab {

ImpactSpeedCounts count_impacts_by_speed(const EventLog& events, double threshold) {
    ImpactSpeedCounts c;
    for (const ImpactEvent& e : events) {
        if (e.kind == EventKind::wrap) continue;
        (std::fabs(e.vn_in) < threshold ? c.slow : c.fast) += 1;
    }
    return c;
}

}  // namespace eulerlab
