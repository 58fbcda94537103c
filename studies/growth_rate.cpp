#include "studies/growth_rate.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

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
    Eigen::MatrixXd a(n, 2);
    Eigen::VectorXd y(n);
    for (std::size_t k = 0; k < n; ++k) {
        a(Eigen::Index(k), 0) = 1.0;
        a(Eigen::Index(k), 1) = t[begin + k];
        y(Eigen::Index(k)) = std::log(separation[begin + k]);
    }
    const Eigen::Vector2d c = a.colPivHouseholderQr().solve(y);
    const double ssr = (a * c - y).squaredNorm();
    // Var(slope) = s² (AᵀA)⁻¹₁₁ with s² the residual variance over n - 2 degrees of freedom.
    const Eigen::Matrix2d cov = (a.transpose() * a).inverse();
    g.rate = c(1);
    g.rate_se = std::sqrt(ssr / double(n - 2) * cov(1, 1));
    g.t_begin = t[begin];
    g.t_end = t[end - 1];
    g.points = n;
    g.horizon = g.rate > 0.0 ? std::log(threshold / delta0) / g.rate : nan;
    return g;
}

}  // namespace eulerlab
