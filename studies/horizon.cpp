#include "studies/horizon.h"

#include <algorithm>
#include <cstdio>

#include "reference/compare.h"
#include "studies/quantile.h"

namespace eulerlab {

ParticleErrors particle_errors(const Trajectory& run, const Trajectory& reference, const WorldDef& world,
                               double threshold) {
    compare_trajectories(run, reference, world);  // throws unless the samples correspond
    ParticleErrors pe;
    if (run.t.empty()) return pe;
    const std::size_t n = run.samples[0].size();
    pe.max_error.assign(n, 0.0);
    pe.first_exceed.assign(n, run.t.back());
    std::vector<char> exceeded(n, 0);
    for (std::size_t k = 0; k < run.t.size(); ++k) {
        for (std::size_t i = 0; i < n; ++i) {
            const double d = position_difference(run.samples[k], reference.samples[k], i, world);
            pe.max_error[i] = std::max(pe.max_error[i], d);
            if (!exceeded[i] && d > threshold) {
                exceeded[i] = 1;
                pe.first_exceed[i] = run.t[k];
            }
        }
    }
    return pe;
}

bool Horizon::censored(double q) const { return quantile_censored(q, particles, never_exceeded); }

std::string horizon_text(const Horizon& h, double q) {
    const double v = q < 0.3 ? h.p10 : q < 0.7 ? h.median : h.p90;
    char b[32];
    if (h.censored(q)) std::snprintf(b, sizeof b, ">%.4g", h.t_end);
    else std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

Horizon horizon_of(const ParticleErrors& pe, double t_end, double threshold) {
    Horizon h;
    h.threshold = threshold;
    h.t_end = t_end;
    h.particles = pe.first_exceed.size();
    if (h.particles == 0) return h;
    for (double m : pe.max_error) h.never_exceeded += m <= threshold;
    h.p10 = quantile(pe.first_exceed, 0.1);
    h.median = quantile(pe.first_exceed, 0.5);
    h.p90 = quantile(pe.first_exceed, 0.9);
    return h;
}

}  // namespace eulerlab
