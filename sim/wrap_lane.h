// The book's wrap of one coordinate without events, as two selects (branch-free, it
// vectorises): above hi it becomes 0, then below lo it becomes the extent, the same two
// tests in the same order as wrap_positions' loop with events. A wrapping axis has
// hi = extent and lo = 0; hi = +inf and lo = -inf keep every coordinate as it is (the
// folded loop of sim/fused_kick.cpp, whose axes may not wrap).
#pragma once

#include "sim/isa.h"
#include "sim/lane_select.h"

namespace eulerlab {

template <class T>
EULERLAB_HOT_INLINE inline T wrap_lane(T p, T hi, T lo, T extent) {
    p = compare_select(p > hi, T(0), p);
    return compare_select(p < lo, extent, p);
}

}  // namespace eulerlab
