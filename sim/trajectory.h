// A sampled run: the state of every particle at each sample time, in double (a float
// run's values are exact in double and are printed back as float). The simulator and
// the reference both produce one, so compare works on the same type.
#pragma once

#include <vector>

#include "sim/events.h"
#include "sim/plan.h"

namespace eulerlab {

struct Trajectory {
    std::vector<double> t;                 // s, increasing; t[0] = 0, back() = t_end
    std::vector<State<double>> samples;    // samples[k] is the state at t[k]
    EventLog events;
};

}  // namespace eulerlab
