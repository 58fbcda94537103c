// Observed order through impacts with split contacts: a ball dropped from 10 m with
// still-air drag onto the ground (e = 0.6), three bounces in 4.5 s, against the reference
// (CVODE at rtol = atol = 1e-12). Split keeps each integrator's own order: ≈ 2 for heun,
// ≈ 4 for rk4 (discrete and swept contacts are first order through an impact).
//
// The ball also moves sideways at 2 m/s: drag -k|v|v has a discontinuous second
// derivative where v = 0, which a purely vertical bounce crosses at every apex, and a
// step across that point loses RK4 an order (measured: slope ≈ 3 for the vertical drop).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "reference/compare.h"
#include "reference/reference.h"
#include "sim/plan.h"
#include "sim/run.h"
#include "studies/fit.h"

namespace eulerlab {
namespace {

constexpr double sample_dt = 0.3, t_end = 4.5;

Scene drag_drop(IntegratorKind k, double dt) {
    Scene s = bare_scene("split order");
    add_particle(s, {512.0, 110.1}, {2.0, 0.0});
    s.gravity = GravityDef{};
    s.drag = DragDef{};
    s.ground = GroundDef{100.0, 0.6};
    s.run.integrator = k;
    s.run.collisions = CollisionMode::split;
    s.run.response = ResponseMode::impulse;
    s.run.dt = dt;
    s.run.t_end = t_end;
    return s;
}

Trajectory reference_run(const Plan<double>& p, double tol) {
    ReferenceOptions o;
    o.rtol = tol;
    o.atol = tol;
    return integrate_reference(p, uniform_sample_times(t_end, sample_dt), o).trajectory;
}

TEST(SplitOrder, HeunSecondAndRk4FourthOrderThroughImpacts) {
    const Plan<double> rp = compile_plan<double>(drag_drop(IntegratorKind::rk4, sample_dt));
    const Trajectory ref = reference_run(rp, 1e-12);
    const double floor = 10.0 * compare_trajectories(ref, reference_run(rp, 1e-14), rp.world).max_position_error;
    struct Expect { IntegratorKind k; double order; };
    for (const Expect x : {Expect{IntegratorKind::heun, 2.0}, Expect{IntegratorKind::rk4, 4.0}}) {
        std::vector<double> dts, errs;
        for (int k : {2, 3, 4, 5, 6, 8, 10, 12, 15}) {
            const double dt = sample_dt / k;
            const Plan<double> p = compile_plan<double>(drag_drop(x.k, dt));
            RunOptions ro;
            ro.steps_per_sample = k;
            Trajectory tr;
            const RunOutcome out = run_simulation<double>(p, ro, collect_into<double>(tr));
            ASSERT_FALSE(out.instability);
            const double err = compare_trajectories(tr, ref, p.world).max_position_error;
            std::printf("split %s dt %.4g: max position error %.3e m (floor %.1e)\n", to_string(x.k), dt, err, floor);
            if (err < floor) continue;
            dts.push_back(dt);
            errs.push_back(err);
        }
        ASSERT_GE(dts.size(), 6u) << to_string(x.k);
        const double order = fit::power(dts, errs).p;
        std::printf("split %s: observed order %.3f over %zu points\n", to_string(x.k), order, dts.size());
        EXPECT_NEAR(order, x.order, 0.15) << to_string(x.k);
    }
}

}  // namespace
}  // namespace eulerlab
