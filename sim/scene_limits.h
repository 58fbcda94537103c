// What a scene's numbers must respect so that a run can be carried out at all in its
// arithmetic and in bounded time: refused at load time (scene_toml.cpp) with the key's
// position, rather than found as inf in a CSV or as a hang.
#pragma once

#include "sim/scene.h"

namespace eulerlab {

// At most this many steps of dt in a run: t_end/dt beyond it is refused (it would run
// for days, and beyond 2^63 the step count overflows).
inline constexpr double max_steps = 1e9;

// The finite values an arithmetic holds without losing them: magnitudes up to largest,
// and nonzero ones from smallest_normal up (below it, a mass or a step is 0 or loses
// its digits, and 1/m overflows).
struct ArithmeticRange {
    double largest;
    double smallest_normal;
    const char* name;  // "float", "double"
};
ArithmeticRange arithmetic_range(ScalarKind k);

// The smallest run.adaptive_tolerance (m/s) that the arithmetic can meet:
// 1000 eps v_scale, v_scale = max(1 m/s, the largest initial speed of the scene, |g| dt).
// Step doubling compares two velocities that differ by the local error; below about
// 1000 rounding units of the speed the difference is rounding noise and never falls
// below the tolerance, so every step would shrink to h_min.
double min_adaptive_tolerance(const Scene& scene);

}  // namespace eulerlab
