// The report's split of impacts by approach speed (studies/impact_speeds.h).
#include <gtest/gtest.h>

#include "studies/impact_speeds.h"

namespace eulerlab {
namespace {

// Impacts split at a speed: wrap events are not impacts, the threshold itself counts as
// fast, the sign of vn_in does not matter.
TEST(ImpactSpeeds, SplitsAtTheThresholdAndSkipsWraps) {
    EventLog log;
    log.push_back({0.0, 0, EventKind::ground, -1, -0.5, 0.3});
    log.push_back({0.1, 0, EventKind::obstacle, 2, -0.98, 0.5});
    log.push_back({0.2, 1, EventKind::wrap, -1, -5.0, -5.0});
    log.push_back({0.3, 1, EventKind::ground, -1, -3.0, 1.8});
    log.push_back({0.4, 2, EventKind::obstacle, 0, 0.2, -0.1});
    const ImpactSpeedCounts c = count_impacts_by_speed(log, 0.98);
    EXPECT_EQ(c.slow, 2u);
    EXPECT_EQ(c.fast, 2u);
}

}  // namespace
}  // namespace eulerlab
