// Small scenes built in code for the simulator tests.
#pragma once

#include <cmath>

#include "sim/plan.h"
#include "sim/run.h"
#include "sim/scene.h"
#include "sim/step.h"
#include "sim/world.h"

namespace eulerlab::test {

// One particle, nothing else: add the effects a test needs.
inline Scene one_particle(Vec2d position, Vec2d velocity, double dt, double t_end) {
    Scene s = bare_scene("test");
    s.run.dt = dt;
    s.run.t_end = t_end;
    add_particle(s, position, velocity);
    return s;
}

template <class T>
World<T> advance(const Plan<T>& plan, long long steps, bool events = false) {
    World<T> w = make_world(plan, events);
    for (long long k = 0; k < steps; ++k) step(w);
    return w;
}

}  // namespace eulerlab::test
