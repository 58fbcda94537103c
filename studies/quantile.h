// Quantiles over particles, for ensemble figures of chaotic scenes (error budget,
// predictability horizon).
#pragma once

#include <cstddef>
#include <vector>

namespace eulerlab {

// The q-quantile (0 <= q <= 1) of v by linear interpolation between order statistics
// (the value at position q·(n-1) of the sorted values). v must not be empty.
double quantile(std::vector<double> v, double q);

// Whether that quantile of n values touches the `censored` largest ones (values that
// stand for "at least": a particle whose error never exceeds the threshold counts as
// t_end). The interpolation reads the order statistics floor and ceil of q·(n-1); the
// quantile is then only a lower bound.
bool quantile_censored(double q, std::size_t n, std::size_t censored);

}  // namespace eulerlab
