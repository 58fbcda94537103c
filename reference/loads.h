// The net force on one particle in the reference's continuous model: every force the plan
// holds, at all times (the book drops them on a collision step; the reference has no steps).
// The force laws themselves are sim/forces.h, the same code the simulator calls.
#pragma once

#include <cstddef>

#include "sim/plan.h"

namespace eulerlab {

struct Force2 {
    double x = 0.0, y = 0.0;  // N
};

// Gravity m g, still-air drag, wind (book: constant force along the wind direction;
// relative: drag on v - w, which replaces still-air drag, never added to it).
Force2 net_force(const Plan<double>& plan, std::size_t id, double vx, double vy);

// The part of the force that does not depend on the velocity (gravity and the book's wind),
// and the drag constant k of F = k |v - w| (v - w) (0 without aerodynamic drag). Used for
// speed bounds, not for the right-hand side.
Force2 constant_force(const Plan<double>& plan, std::size_t id);
double drag_constant_of(const Plan<double>& plan, std::size_t id);

}  // namespace eulerlab
