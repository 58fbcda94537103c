// The resting rule shared by the reference solver and the simulator's split contacts: a
// rebound whose normal speed is below kRestSpeed is set to zero, and the particle then
// rests (slides) on the surface for as long as the net force pushes it into it. Without
// it the Zeno sequence of ever smaller bounces never ends. Why 1e-4 m/s, and the error it
// causes, is documented at ReferenceOptions::rest_speed (reference/reference.h).
#pragma once

namespace eulerlab {

inline constexpr double kRestSpeed = 1e-4;  // m/s

}  // namespace eulerlab
