// Ensemble figures of the book-against-reference comparison: the two-sample
// Kolmogorov-Smirnov test on cases worked by hand, the growth-rate fit on a synthetic
// exponential, the horizon quantiles, and the perturbed reference ensemble on a small
// book-text scene.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "reference/reference.h"
#include "sim/plan.h"
#include "sim/scene_toml.h"
#include "studies/comparison.h"
#include "studies/growth_rate.h"
#include "studies/horizon.h"
#include "studies/ks_test.h"
#include "studies/perturbed_ensemble.h"
#include "studies/quantile.h"

namespace eulerlab {
namespace {

// a = {1, 2, 3, 4}, b = {3, 4, 5, 6, 7}: after x = 4, F_a = 4/4 and F_b = 2/5, the
// largest gap (after 2: 2/4 - 0; after 3: 3/4 - 1/5 = 0.55; after 5: 1 - 3/5 = 0.4).
TEST(KsTest, DistanceOfAHandWorkedPair) {
    const KsResult r = ks_two_sample({4, 2, 1, 3}, {7, 3, 5, 4, 6});
    EXPECT_DOUBLE_EQ(r.distance, 0.6);
    EXPECT_EQ(r.n, 4u);
    EXPECT_EQ(r.m, 5u);
    // 1.358·sqrt(9/20)
    EXPECT_NEAR(r.critical_5, 1.35810 * std::sqrt(9.0 / 20.0), 1e-4);
}

// Ties: a = {1, 1, 2}, b = {1, 2, 2}. Both CDFs are read after every copy of a value:
// after 1, F_a = 2/3 and F_b = 1/3; after 2 both are 1. D = 1/3, not the 2/3 that
// stepping through a's copies one at a time would give.
TEST(KsTest, TiesAreStepsOfBothCdfs) {
    EXPECT_NEAR(ks_two_sample({1, 1, 2}, {1, 2, 2}).distance, 1.0 / 3.0, 1e-15);
    const KsResult same = ks_two_sample({3, 1, 2}, {1, 2, 3});
    EXPECT_EQ(same.distance, 0.0);
    EXPECT_EQ(same.p_value, 1.0);
    EXPECT_EQ(ks_two_sample({0, 1}, {5, 6}).distance, 1.0);
}

// Kolmogorov's distribution: Q(1) = 0.2700 (tables), Q(1.3581) = 0.05 (the 5 % point
// behind the critical value), Q(1.6276) = 0.01.
TEST(KsTest, KolmogorovSurvivalAtTabulatedPoints) {
    EXPECT_NEAR(kolmogorov_survival(1.0), 0.26999967, 1e-7);
    EXPECT_NEAR(kolmogorov_survival(1.3581), 0.05, 1e-4);
    EXPECT_NEAR(kolmogorov_survival(1.6276), 0.01, 1e-4);
    EXPECT_EQ(kolmogorov_survival(0.1), 1.0);
    // 100 against 100 values half a spread apart: rejected far below 5 %.
    std::vector<double> a, b;
    for (int i = 0; i < 100; ++i) {
        a.push_back(i);
        b.push_back(i + 50);
    }
    const KsResult r = ks_two_sample(a, b);
    EXPECT_DOUBLE_EQ(r.distance, 0.5);
    EXPECT_NEAR(r.critical_5, 0.19206, 1e-4);
    EXPECT_LT(r.p_value, 1e-9);
}

// A separation that stays at delta0 = 1e-6 m until 3 s, grows as exp(0.8 (t - 3)), and
// freezes at 1e-3 m (particles at rest), sampled every 0.1 s to 30 s. The rule fits
// from 1.25·delta0 to half the plateau, all on the exponential: λ exactly.
TEST(GrowthRate, RecoversASyntheticExponential) {
    const double delta0 = 1e-6, rate = 0.8, plateau = 1e-3;
    std::vector<double> t, d;
    for (int k = 0; k <= 300; ++k) {
        t.push_back(0.1 * k);
        d.push_back(std::min(plateau, delta0 * std::exp(rate * std::max(0.0, t.back() - 3.0))));
    }
    const GrowthFit g = fit_growth_rate(t, d, delta0, 1.0);
    EXPECT_NEAR(g.rate, rate, 1e-10);
    EXPECT_LT(g.rate_se, 1e-9);
    // First sample with d >= 1.25e-6: t - 3 >= ln 1.25 / 0.8 = 0.279 -> 3.3 s; first at
    // half the plateau, 5e-4: t - 3 >= ln 500 / 0.8 = 7.77 -> 10.8 s.
    EXPECT_NEAR(g.t_begin, 3.3, 1e-9);
    EXPECT_NEAR(g.t_end, 10.8, 1e-9);
    EXPECT_EQ(g.points, 76u);
    EXPECT_NEAR(g.horizon, std::log(1e6) / rate, 1e-8);

    // The threshold ends the range when it comes before half the plateau.
    const GrowthFit capped = fit_growth_rate(t, d, delta0, 1e-4);
    EXPECT_NEAR(capped.t_end, 3.0 + std::ceil(10.0 * std::log(100.0) / rate) / 10.0, 1e-9);
    EXPECT_NEAR(capped.rate, rate, 1e-10);

    // Cut off by the end of the run (still growing at 8 s): the range runs to the end.
    t.resize(81);
    d.resize(81);
    const GrowthFit cut = fit_growth_rate(t, d, delta0, 1.0);
    EXPECT_NEAR(cut.t_end, 8.0, 1e-9);
    EXPECT_EQ(cut.points, 48u);  // 3.3 ... 8.0 s
    EXPECT_NEAR(cut.rate, rate, 1e-10);
}

TEST(GrowthRate, NoGrowthGivesNoRate) {
    const std::vector<double> t{0, 1, 2, 3, 4}, d(5, 1e-6);
    EXPECT_TRUE(std::isnan(fit_growth_rate(t, d, 1e-6, 1.0).rate));
    // Growth by less than 2.5x: half the largest is below the start of the range.
    const std::vector<double> small{1e-6, 1.3e-6, 1.6e-6, 2e-6, 2.4e-6};
    EXPECT_TRUE(std::isnan(fit_growth_rate(t, small, 1e-6, 1.0).rate));
    // Growth to 3x within two samples: a range of 2 samples is no fit.
    const std::vector<double> brief{1e-6, 1e-6, 1e-6, 1.3e-6, 3e-6};
    EXPECT_TRUE(std::isnan(fit_growth_rate(t, brief, 1e-6, 1.0).rate));
}

// Ten particles exceed the threshold at 1, 2, ..., 10 s: order statistics at q·9.
TEST(Horizon, QuantilesOverParticles) {
    ParticleErrors pe;
    for (int i = 1; i <= 10; ++i) {
        pe.first_exceed.push_back(i);
        pe.max_error.push_back(5.0);
    }
    Horizon h = horizon_of(pe, 30.0, 1.0);
    EXPECT_DOUBLE_EQ(h.p10, 1.9);
    EXPECT_DOUBLE_EQ(h.median, 5.5);
    EXPECT_DOUBLE_EQ(h.p90, 9.1);
    EXPECT_EQ(h.never_exceeded, 0u);
    EXPECT_EQ(horizon_text(h, 0.9), "9.1");

    // Two of them never exceed it (counted as t_end = 10 s): the 90th percentile reads
    // the 9th and 10th order statistics, so it is only a lower bound; the median is not.
    pe.max_error[8] = pe.max_error[9] = 0.5;
    h = horizon_of(pe, 10.0, 1.0);
    EXPECT_EQ(h.never_exceeded, 2u);
    EXPECT_TRUE(h.censored(0.9));
    EXPECT_FALSE(h.censored(0.5));
    EXPECT_EQ(horizon_text(h, 0.9), ">10");
    EXPECT_EQ(horizon_text(h, 0.5), "5.5");
    EXPECT_TRUE(quantile_censored(0.5, 10, 5));   // ceil(4.5) = 5 = 10 - 5
    EXPECT_FALSE(quantile_censored(0.5, 10, 4));
}

// The perturbed ensemble on 20 book-text particles: the separation grows (the obstacles
// are convex) and stays in the linear regime, so a 10x larger perturbation gives 10x
// the separation at every sample and the same rate.
TEST(PerturbedEnsemble, SeparationGrowsAndScalesWithThePerturbation) {
    const Scene scene = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/book-text.toml",
                                        {"particles.count=20"});
    const Plan<double> plan = compile_plan<double>(scene);
    const ReferenceOptions opt;
    const ReferenceResult ref = integrate_reference(plan, run_sample_times(scene, 1), opt);
    EnsembleOptions eo;
    const PerturbedEnsemble a = perturbed_ensemble(plan, ref.trajectory, opt, eo);
    eo.perturbation = 1e-5;
    const PerturbedEnsemble b = perturbed_ensemble(plan, ref.trajectory, opt, eo);
    ASSERT_EQ(a.median_separation.size(), ref.trajectory.t.size());
    EXPECT_NEAR(a.median_separation.front(), 1e-6, 1e-12);
    std::printf("[measured] 20 book-text particles: rate %.4g 1/s over %g-%g s, final median separation %.3g m\n",
                a.fit.rate, a.fit.t_begin, a.fit.t_end, a.median_separation.back());
    EXPECT_GT(a.fit.rate, 0.0);
    EXPECT_GT(a.median_separation.back(), 4e-6);
    EXPECT_GT(a.growth_factor, 4.0);
    for (std::size_t k = 0; k < a.median_separation.size(); ++k)
        EXPECT_NEAR(b.median_separation[k] / a.median_separation[k], 10.0, 0.1) << "t = " << a.t[k];
    EXPECT_NEAR(b.fit.rate, a.fit.rate, 1e-3 * a.fit.rate);
}

}  // namespace
}  // namespace eulerlab
