// Numbers in the studies' sentences: significant digits, fixed decimals, and a value with
// its standard uncertainty.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace eulerlab::text {

inline std::string fmt(double v, int digits = 3) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

inline std::string fixed(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// value ± uncertainty, with the uncertainty to two significant digits (2 to 6 decimals).
inline std::string plus_minus(double v, double u) {
    int decimals = 2;
    if (u > 0.0 && std::isfinite(u)) decimals = std::clamp(1 - int(std::floor(std::log10(u))), 2, 6);
    return fixed(v, decimals) + " ± " + fixed(u, decimals);
}

}  // namespace eulerlab::text
