#include "studies/quantile.h"

#include <algorithm>
#include <cmath>

namespace eulerlab {

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    const double pos = q * static_cast<double>(v.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

bool quantile_censored(double q, std::size_t n, std::size_t censored) {
    if (n == 0 || censored == 0) return false;
    const std::size_t top = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n - 1)));
    return top >= n - std::min(censored, n);
}

}  // namespace eulerlab
