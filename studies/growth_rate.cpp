#include "studies/growth_rate.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "studies/fit.h"

namespace eulerlab {

GrowthFit fit_growth_rate(const std::vector<double>& t, const std::vector<double>& separation, double delta0,
                          double threshold) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    constexpr double kStart = 1.25;  // growth under way: a quarter above the start
    GrowthFit g;
    g.rate = g.rate_se = g.t_begin = g.t_end = g.horizon = nan;
    if (separation.empty()) return g;
    // Still growing at the last sample: the run ended the growth, not saturation, so the
    // range runs to the end (or the threshold).
    const auto top = std::max_element(separation.begin(), separation.end());
    const double stop = top + 1 == separation.end() ? threshold : std::min(0.5 * *top, threshold);
    std::size_t begin = 0;
    while (begin < t.size() && separation[begin] < kStart * delta0) ++begin;
    std::size_t end = begin;  // one past the last sample fitted
    while (end < t.size() && separation[end] < stop) ++end;
    if (end < t.size()) ++end;  // the sample that reached it closes the range
    const std::size_t n = end - begin;
    if (n < 3 || !(stop > kStart * delta0) || !(*top >= 2.5 * delta0)) return g;
    std::vector<double> ts(t.begin() + long(begin), t.begin() + long(end)), ls;
    for (std::size_t k = begin; k < end; ++k) ls.push_back(std::log(separation[k]));
    const fit::Line l = fit::line(ts, ls);
    g.rate = l.slope;
    g.rate_se = l.se_slope;
    g.t_begin = t[begin];
    g.t_end = t[end - 1];
    g.points = n;
    g.horizon = g.rate > 0.0 ? std::log(threshold / delta0) / g.rate : nan;
    return g;
}

}  // namespace eulerlab
