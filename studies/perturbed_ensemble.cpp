#include "studies/perturbed_ensemble.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "reference/compare.h"
#include "sim/rng.h"
#include "studies/quantile.h"

namespace eulerlab {

PerturbedEnsemble perturbed_ensemble(const Plan<double>& plan, const Trajectory& reference,
                                     const ReferenceOptions& opt, const EnsembleOptions& eo) {
    Plan<double> moved = plan;
    Rng rng = make_rng(eo.seed, RngStream::study);
    for (std::size_t i = 0; i < moved.particle_count(); ++i) {
        const double angle = rng.uniform_real(0.0, 2.0 * std::numbers::pi);
        moved.initial.x[i] += eo.perturbation * std::cos(angle);
        moved.initial.y[i] += eo.perturbation * std::sin(angle);
    }
    const ReferenceResult r = integrate_reference(moved, reference.t, opt);
    PerturbedEnsemble e;
    e.perturbation = eo.perturbation;
    e.t = reference.t;
    e.stats = r.stats;
    const ParticleErrors pe = particle_errors(r.trajectory, reference, plan.world, eo.threshold);
    e.horizon = horizon_of(pe, reference.t.back(), eo.threshold);
    const std::size_t n = plan.particle_count();
    std::vector<double> d(n);
    // The median, not the mean of the logs: a particle that comes to rest in a corner
    // (between an obstacle and the ground) does so at the same point in both runs, and
    // a separation of exactly zero would sink a geometric mean.
    for (std::size_t k = 0; k < e.t.size(); ++k) {
        for (std::size_t i = 0; i < n; ++i)
            d[i] = position_difference(r.trajectory.samples[k], reference.samples[k], i, plan.world);
        e.median_separation.push_back(n ? quantile(d, 0.5) : 0.0);
    }
    for (std::size_t k = 0; k < e.t.size(); ++k) {
        if (e.median_separation[k] / eo.perturbation <= e.growth_factor) continue;
        e.growth_factor = e.median_separation[k] / eo.perturbation;
        e.growth_factor_time = e.t[k];
    }
    e.fit = fit_growth_rate(e.t, e.median_separation, eo.perturbation, eo.threshold);
    return e;
}

}  // namespace eulerlab
