// The time of outer step k (step_time, sim/run.h) with the divisor it derives from dt
// formed once per dt instead of once per step: the rounding and the two divisions cost a
// one-particle world's step a few per cent (the stability study's long runs).
#pragma once

#include <cmath>

namespace eulerlab {

struct StepClock {
    double dt = NAN;       // s: the step the divisor below was formed for (NaN: none yet)
    double divisor = 0.0;  // N when dt is 1/N to 1e-12 (then k/N is the double nearest k·dt), else 0

    double time(long long k, double step) {
        if (!(step == dt)) {
            dt = step;
            const double inv = std::round(1.0 / step);
            divisor = inv >= 1.0 && std::fabs(inv * step - 1.0) < 1e-12 ? inv : 0.0;
        }
        return divisor > 0.0 ? double(k) / divisor : double(k) * step;
    }
};

}  // namespace eulerlab
