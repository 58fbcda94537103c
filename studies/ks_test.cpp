#include "studies/ks_test.h"

#include <algorithm>
#include <cmath>

namespace eulerlab {

double kolmogorov_survival(double lambda) {
    // Below λ = 0.2 the alternating series converges slowly, and Q is 1 to within 1e-12
    // (the CDF there is about sqrt(2π)/λ·exp(-π²/(8λ²)) = 5e-13 at 0.2).
    if (lambda < 0.2) return 1.0;
    double sum = 0.0;
    for (int k = 1; k <= 100; ++k) {
        const double term = std::exp(-2.0 * k * k * lambda * lambda);
        sum += (k % 2 == 1 ? term : -term);
        if (term < 1e-16 * sum) break;
    }
    return std::clamp(2.0 * sum, 0.0, 1.0);
}

KsResult ks_two_sample(std::vector<double> a, std::vector<double> b) {
    KsResult r;
    r.n = a.size();
    r.m = b.size();
    if (a.empty() || b.empty()) return r;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    const double n = double(r.n), m = double(r.m);
    std::size_t i = 0, j = 0;
    while (i < a.size() || j < b.size()) {
        // The next distinct value of the two samples; step past all its copies in both.
        const double x = j == b.size() || (i < a.size() && a[i] <= b[j]) ? a[i] : b[j];
        while (i < a.size() && a[i] == x) ++i;
        while (j < b.size() && b[j] == x) ++j;
        r.distance = std::max(r.distance, std::fabs(double(i) / n - double(j) / m));
    }
    const double ne = n * m / (n + m);
    const double s = std::sqrt(ne);
    r.p_value = kolmogorov_survival((s + 0.12 + 0.11 / s) * r.distance);
    // 1.358 = sqrt(-ln(0.05 / 2) / 2), the 5 % point of Kolmogorov's distribution.
    r.critical_5 = std::sqrt(-0.5 * std::log(0.025)) / s;
    return r;
}

}  // namespace eulerlab
