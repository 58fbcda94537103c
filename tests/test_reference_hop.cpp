// A hop that lies wholly inside one solver step: the particle leaves an obstacle's
// surface (v.n > 0), rises, falls back in and out again before the step ends. Neither
// the boundary function (>= 0 at both ends) nor the turning-point function (> 0 at both
// ends: the maximum and the minimum of the distance cancel) changes sign over the step,
// so nothing is found and the particle passes through the obstacle's rim.
//
// Found on book-text, seed 7, particle 9 (eulerlab_reference_cost --particles 40 --seed 7
// --solvers cvode_adams,gsl_rk8pd --rtols 1e-13: the solvers 6.7e-2 m apart, all other
// particles within 2e-8 m): it skims obstacle 2 at 11 m/s in a Zeno sequence of hops. After
// the impact at 20.4006 s (rebound 1.28e-3 m/s) GSL's next step ran 0.0994 s (the step
// size carries over a restart) and contained the hop to CVODE's next impact, 9.6 ms
// later; the free path dipped 9.1e-5 m into the obstacle (at 20.452 s) and left it. GSL
// missed that impact and the two after it (rebounds 6.5e-4, 3.2e-4 m/s, then 1.4e-4 m/s,
// above the rest speed), at every rtol from 1e-10 to 1e-13: a missed contact under the
// model (s <= 0 with v.n < 0), not a tolerance effect. CVODE restarts with small steps
// and sees every hop. Here the particle starts from CVODE's sample at 20.3 s with only
// that obstacle.
#include <gtest/gtest.h>

#include <cmath>

#include "reference/compare.h"
#include "reference/reference.h"
#include "test_reference_scenes.h"

namespace eulerlab {
namespace {

using testing::bare_scene;
using testing::obstacle_at;
using testing::options_for;
using testing::particle_at;

constexpr double kCx = 564.0, kCy = 170.0, kR = 20.0;  // obstacle 2 of that scene

Scene hop_scene() {
    Scene s = bare_scene();
    s.world.width = 1024.0;
    s.world.height = 768.0;
    s.gravity = GravityDef{};
    s.drag = DragDef{};
    s.wind = WindDef{};  // the book's constant 10 m/s wind force
    s.particle.push_back(particle_at(576.14363682061537, 186.01731448370728, 8.5929363122466693, -6.5288204650397077));
    s.obstacle.push_back(obstacle_at(kCx, kCy, kR, 100.0, 0.6));
    s.run.t_end = 0.3;
    s.run.dt = 0.1;
    return s;
}

std::size_t obstacle_impacts(const ReferenceResult& r) {
    std::size_t n = 0;
    for (const ImpactEvent& e : r.trajectory.events) n += e.kind == EventKind::obstacle;
    return n;
}

class Hop : public ::testing::TestWithParam<ReferenceSolver> {};

// Before GSL's hop cap (reference/gsl_backend.cpp, hop_cap) it found 5 and was 5.6e-4 m
// from CVODE at 0.3 s.
// CVODE finds 8 impacts in 0.3 s, the last at 0.1244 s with a rebound of 1.41e-4 m/s, and
// the particle then leaves the obstacle. Every solver must find the same impacts and
// follow the same path (the solvers agree to 1e-8 m on this scene's other particles).
TEST_P(Hop, EveryHopOfTheSequenceIsAnImpact) {
    const Plan<double> plan = compile_plan<double>(hop_scene());
    const std::vector<double> times = uniform_sample_times(0.3, 0.1);
    const ReferenceResult cvode = integrate_reference(plan, times, options_for(ReferenceSolver::cvode_adams, 1e-12));
    ASSERT_EQ(obstacle_impacts(cvode), 8u);
    const ReferenceResult r = integrate_reference(plan, times, options_for(GetParam(), 1e-12));
    EXPECT_EQ(obstacle_impacts(r), 8u);
    EXPECT_LT(compare_trajectories(r.trajectory, cvode.trajectory, plan.world).max_position_error, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Solvers, Hop, ::testing::Values(ReferenceSolver::cvode_adams, ReferenceSolver::gsl_rk8pd),
                         [](const ::testing::TestParamInfo<ReferenceSolver>& p) { return testing::solver_name(p.param); });

}  // namespace
}  // namespace eulerlab
