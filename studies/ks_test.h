// The two-sample Kolmogorov-Smirnov test: do two samples (the book's final x of every
// particle and the reference's, say) come from one distribution? Distribution-level
// agreement is what a chaotic scene can still be judged on when single trajectories
// have long parted.
#pragma once

#include <cstddef>
#include <vector>

namespace eulerlab {

struct KsResult {
    double distance = 0.0;    // D = max over x of |F_a(x) - F_b(x)|, the empirical CDFs
    double p_value = 1.0;     // asymptotic (Kolmogorov's distribution, Stephens' small-sample factor)
    double critical_5 = 0.0;  // D above which the test rejects at 5 %: 1.358·sqrt((n+m)/(n·m))
    std::size_t n = 0, m = 0;
};

// D over all x, ties included (both CDFs are read after every value equal to x). For
// integer-valued samples (impacts per particle) the p-value is conservative: the
// continuous-distribution null overstates it.
KsResult ks_two_sample(std::vector<double> a, std::vector<double> b);

// Kolmogorov's survival function Q(λ) = 2 Σ_{k>=1} (-1)^(k-1) exp(-2 k² λ²): the
// probability that sqrt(n_e)·D exceeds λ for large samples.
double kolmogorov_survival(double lambda);

}  // namespace eulerlab
