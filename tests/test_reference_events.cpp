// Event location and the impulse law of the reference: grazing passes, obstacle mass,
// wrap, resting on an obstacle and in a corner; nothing ever sinks into a surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "reference/compare.h"
#include "reference/reference.h"
#include "sim/run.h"
#include "test_reference_scenes.h"

namespace eulerlab {
namespace {

using testing::bare_scene;
using testing::obstacle_at;
using testing::options_for;
using testing::particle_at;

constexpr double kInf = std::numeric_limits<double>::infinity();

class Events : public ::testing::TestWithParam<ReferenceSolver> {};

// A straight pass at 10 m/s past an obstacle of radius 0.5 m that it clips by delta:
// 1e-6 m (the contact would last 2 sqrt(2 rho delta) / v = 0.22 ms) and 1e-12 m (0.2 us).
// With no forces the motion is exactly linear and the solvers' steps grow without bound
// when max_step is unlimited, so a step can contain the whole contact and the distance
// changes sign twice within it. The turning-point root (closest approach) is found
// whatever the step: SUNDIALS' rootfinder, narrowing the step towards it, meets the
// distance's own sign change first; for GSL the driver's missed-crossing check at the
// turning point locates it (stats.recovered). Either way the contact time is exact.
TEST_P(Events, GrazingPassIsDetected) {
    const double R = 0.5, r = 0.1, rho = R + r, v = 10.0;
    for (double delta : {1e-6, 1e-12}) {
        for (double max_step : {0.0, kInf}) {
            const double cy = 200.0 + rho - delta;  // particle at y = 200
            Scene sc = bare_scene();
            sc.particle.push_back(particle_at(100.0, 200.0, v, 0.0));
            sc.obstacle.push_back(obstacle_at(150.0, cy, R, kInf, 1.0));
            const Plan<double> plan = compile_plan<double>(sc);
            ReferenceOptions o = options_for(GetParam());
            o.max_step = max_step;
            const ReferenceResult res = integrate_reference(plan, {0.0, 10.0}, o);
            ASSERT_EQ(res.trajectory.events.size(), 1u) << "delta " << delta << " max_step " << max_step;
            const ImpactEvent& e = res.trajectory.events[0];
            EXPECT_EQ(e.kind, EventKind::obstacle);
            EXPECT_EQ(e.target, 0);
            // Contact where the line y = 200 meets the circle of radius rho.
            const double dy = 200.0 - cy;
            const double half_chord = std::sqrt(rho * rho - dy * dy);
            const double t_contact = (50.0 - half_chord) / v;
            const double vn = -v * half_chord / rho;
            std::printf("[measured] grazing %s delta %g max_step %g: t error %.3e s, vn error %.3e m/s (vn %.3e), "
                        "recovered %ld\n",
                        to_string(GetParam()), delta, max_step, e.t - t_contact, e.vn_in - vn, vn, res.stats.recovered);
            // The tangential contact is ill-conditioned: the gap's slope along the track is
            // half_chord / rho = 1.8e-6 at delta = 1e-12, so its rounding (1e-16 m) moves
            // the root by 6e-11 m, 6e-12 s, and turns the normal by 1e-10 rad.
            // Limits: measured (both solvers) x 10, rounded up.
            const bool deep = delta > 1e-9;
            EXPECT_NEAR(e.t, t_contact, deep ? 1e-12 : 5e-11);  // measured 6.7e-14 s, 3.9e-12 s
            EXPECT_NEAR(e.vn_in, vn, deep ? 1e-10 : 1e-8);      // measured 8.4e-12, 6.4e-10 m/s
            // e = 1, infinite mass: the rebound is -vn, unless it is below rest_speed
            // (1.8e-5 m/s at delta = 1e-12), which sets it to zero.
            EXPECT_NEAR(e.vn_out, -vn > o.rest_speed ? -vn : 0.0, 1e-9);
        }
    }
}

// Head-on impact on an obstacle: with infinite mass the rebound is -e vn exactly; with
// mass M the impulse -(vn)(1+e)/(1/m + 1/M) leaves vn (1 - (1+e)/(1 + m/M)). Below
// M = m/e that is still approaching the static obstacle: the impulses repeat (as the
// book's would, step after step) and converge to vn = 0, the particle stops against it.
TEST_P(Events, ObstacleMassInImpulse) {
    const double e = 0.6, m = 1.0, vn = -5.0;
    double worst_t = 0.0, worst_v = 0.0, worst_x = 0.0;
    for (double M : {kInf, 100.0, 2.0, 1.0}) {
        Scene sc = bare_scene();
        sc.particle.push_back(particle_at(100.0, 300.0, 5.0, 0.0));
        sc.obstacle.push_back(obstacle_at(120.0, 300.0, 2.0, M, e));
        const Plan<double> plan = compile_plan<double>(sc);
        const ReferenceResult res = integrate_reference(plan, {0.0, 5.0}, options_for(GetParam()));
        ASSERT_EQ(res.trajectory.events.size(), 1u);
        const ImpactEvent& ev = res.trajectory.events[0];
        const double one = std::isinf(M) ? -e * vn : vn * (1.0 - (1.0 + e) / (1.0 + m / M));
        const double expected = one > 0.0 ? one : 0.0;
        const State<double>& end = res.trajectory.samples.back();
        worst_t = std::max(worst_t, std::fabs(ev.t - (20.0 - 2.1) / 5.0));
        worst_v = std::max({worst_v, std::fabs(ev.vn_in - vn), std::fabs(ev.vn_out - expected), std::fabs(end.vx[0] + expected)});
        worst_x = std::max(worst_x, std::fabs(end.x[0] - (120.0 - 2.1 - expected * (5.0 - ev.t))));
        EXPECT_NEAR(ev.vn_out, expected, 1e-12) << "M = " << M;
    }
    std::printf("[measured] obstacle mass %s: time %.3e s, speed %.3e m/s, final x %.3e m\n", to_string(GetParam()),
                worst_t, worst_v, worst_x);
    EXPECT_LT(worst_t, 5e-13);  // measured 4.4e-16 s (adams), 4.9e-14 s (gsl)
    EXPECT_LT(worst_v, 1e-14);  // measured 4.4e-16 m/s
    EXPECT_LT(worst_x, 2e-13);  // measured 1.4e-14 m
}

// The book code's contact law with an overlap tolerance: a particle falling straight
// onto the top of an obstacle (tol = 1 m, no drag) makes contact when its centre is
// r + R + tol above the obstacle's, at t1 = sqrt(2 (h0 - r - R - tol) / g); it is moved
// down by tol to touching and leaves at q = (1 + e)/(1 + m/M) - 1 times its approach
// speed. A rebound u that climbs above the shell (u² > 2 g tol) meets it again after
// (u + sqrt(u² - 2 g tol)) / g at speed sqrt(u² - 2 g tol); the first rebound that does
// not (u² < 2 g tol) turns at height u²/(2g) inside the shell, which is a contact again
// (s <= tol, v.n < 0), at v.n = 0: it is moved in to touching and stays on top.
TEST_P(Events, OverlapToleranceShellIsTheContact) {
    const double R = 20.0, r = 0.1, tol = 1.0, e = 0.6, M = 100.0, m = 1.0, g = 9.8;
    const double cx = 500.0, cy = 300.0, y0 = 400.0;
    Scene sc = bare_scene();
    sc.particle.push_back(particle_at(cx, y0));
    ObstacleDef ob = obstacle_at(cx, cy, R, M, e);
    ob.overlap_tolerance = tol;
    sc.obstacle.push_back(ob);
    sc.gravity = GravityDef{};
    const Plan<double> plan = compile_plan<double>(sc);
    const double t_end = 30.0;
    const ReferenceResult res = integrate_reference(plan, uniform_sample_times(t_end, 0.01), options_for(GetParam()));

    // The closed form: impact times, approach and rebound speeds.
    const double q = (1.0 + e) / (1.0 + m / M) - 1.0;
    std::vector<double> t_hit, v_in;
    double t = std::sqrt(2.0 * (y0 - (cy + R + r + tol)) / g), v = g * t;
    while (true) {
        t_hit.push_back(t);
        v_in.push_back(v);
        const double u = q * v;
        if (u * u <= 2.0 * g * tol) break;
        const double v_next = std::sqrt(u * u - 2.0 * g * tol);
        t += (u + v_next) / g;
        v = v_next;
    }
    const double u_last = q * v_in.back(), t_settle = t_hit.back() + u_last / g;
    ASSERT_EQ(res.trajectory.events.size(), t_hit.size());
    double worst_t = 0.0, worst_v = 0.0;
    for (std::size_t j = 0; j < t_hit.size(); ++j) {
        const ImpactEvent& ev = res.trajectory.events[j];
        EXPECT_EQ(ev.kind, EventKind::obstacle);
        worst_t = std::max(worst_t, std::fabs(ev.t - t_hit[j]));
        worst_v = std::max({worst_v, std::fabs(ev.vn_in + v_in[j]), std::fabs(ev.vn_out - q * v_in[j])});
    }
    // Between the impacts the centre flies from the surface: y = cy + R + r + u s - g s²/2,
    // s the time since the impact (the jump by tol is in it); after the last turn it rests
    // on top.
    double worst_y = 0.0;
    for (std::size_t k = 0; k < res.trajectory.t.size(); ++k) {
        const double tk = res.trajectory.t[k], yk = res.trajectory.samples[k].y[0];
        double expected = 0.0;
        if (tk < t_hit[0]) {
            expected = y0 - 0.5 * g * tk * tk;
        } else if (tk >= t_settle) {
            expected = cy + R + r;
        } else {
            std::size_t j = 0;
            while (j + 1 < t_hit.size() && tk >= t_hit[j + 1]) ++j;
            const double sj = tk - t_hit[j], u = q * v_in[j];
            expected = cy + R + r + u * sj - 0.5 * g * sj * sj;
        }
        // Samples within 1e-9 s of a jump may fall on either side of it.
        bool near_jump = std::fabs(tk - t_settle) < 1e-9;
        for (double th : t_hit) near_jump |= std::fabs(tk - th) < 1e-9;
        if (!near_jump) worst_y = std::max(worst_y, std::fabs(yk - expected));
    }
    const State<double>& end = res.trajectory.samples.back();
    std::printf("[measured] overlap shell %s: %zu impacts, time %.3e s, speed %.3e m/s, height %.3e m, "
                "end (%.15g, %.15g) v (%.3e, %.3e)\n",
                to_string(GetParam()), t_hit.size(), worst_t, worst_v, worst_y, end.x[0], end.y[0], end.vx[0],
                end.vy[0]);
    EXPECT_EQ(t_hit.size(), 4u);  // rebounds 22.97, 13.17, 7.25 m/s leave the shell; 3.35 m/s does not
    // Limits: measured x 10, rounded up.
    EXPECT_LT(worst_t, 5e-12);  // measured 3.3e-13 s (adams), 4.1e-13 s (gsl; 1.8e-13 on probes alone)
    EXPECT_LT(worst_v, 1e-11);  // measured 6.0e-13, 6.4e-13 m/s
    EXPECT_LT(worst_y, 3e-11);  // measured 2.4e-12, 2.5e-12 m
    EXPECT_NEAR(end.y[0], cy + R + r, 1e-12);
    EXPECT_NEAR(end.x[0], cx, 1e-12);
    EXPECT_EQ(end.vy[0], 0.0);
}

// Spawned inside the shell (0.5 m above the surface, tol = 1 m, no forces): approaching,
// the particle is in contact at t = 0, moved down to touching and sent back up at once;
// moving away, nothing happens, and it leaves the shell unhindered.
TEST_P(Events, SpawnedInsideTheShell) {
    const double R = 20.0, r = 0.1, tol = 1.0, e = 0.6, M = 100.0, m = 1.0;
    const double q = (1.0 + e) / (1.0 + m / M) - 1.0;
    for (double vy : {-1.0, 1.0}) {
        Scene sc = bare_scene();
        sc.particle.push_back(particle_at(500.0, 300.0 + R + r + 0.5, 0.0, vy));
        ObstacleDef ob = obstacle_at(500.0, 300.0, R, M, e);
        ob.overlap_tolerance = tol;
        sc.obstacle.push_back(ob);
        const Plan<double> plan = compile_plan<double>(sc);
        const ReferenceResult res = integrate_reference(plan, {0.0, 2.0}, options_for(GetParam()));
        const double y_end = res.trajectory.samples.back().y[0];
        if (vy < 0.0) {
            ASSERT_EQ(res.trajectory.events.size(), 1u);
            EXPECT_EQ(res.trajectory.events[0].t, 0.0);
            EXPECT_NEAR(res.trajectory.events[0].vn_out, q, 1e-14);
            EXPECT_NEAR(y_end, 300.0 + R + r + 2.0 * q, 1e-12);  // from the surface, not from the spawn point
        } else {
            EXPECT_TRUE(res.trajectory.events.empty());
            EXPECT_NEAR(y_end, 300.0 + R + r + 0.5 + 2.0, 1e-12);
        }
    }
}

// Spawned inside an obstacle (no tolerance: 2 m below its top, contact shell r + R) and
// thrown up at 10 m/s in gravity: the particle leaves the obstacle, turns at its apex and
// falls back onto the top, where it must hit it (a boundary that starts below zero is
// watched for its next downward crossing) rather than pass into it. One output at 3 s,
// so that no return between the exit and the re-entry tells the driver that it left.
TEST_P(Events, SpawnedInsideLeavesAndComesBack) {
    const double R = 20.0, r = 0.1, v0 = 10.0, g = 9.8, depth = 2.0;
    Scene sc = bare_scene();
    sc.gravity = GravityDef{};
    sc.particle.push_back(particle_at(500.0, 300.0 + R + r - depth, 0.0, v0));
    sc.obstacle.push_back(obstacle_at(500.0, 300.0, R, kInf, 0.5));
    const Plan<double> plan = compile_plan<double>(sc);
    const ReferenceResult res = integrate_reference(plan, {0.0, 3.0}, options_for(GetParam()));
    ASSERT_GE(res.trajectory.events.size(), 1u);
    const ImpactEvent& e = res.trajectory.events[0];
    EXPECT_EQ(e.kind, EventKind::obstacle);
    // Back on the top, y = 300 + R + r: depth above the start, on the way down.
    const double t_hit = (v0 + std::sqrt(v0 * v0 - 2.0 * g * depth)) / g;
    EXPECT_NEAR(e.t, t_hit, 1e-9);
    EXPECT_NEAR(e.vn_in, -std::sqrt(v0 * v0 - 2.0 * g * depth), 1e-8);
    for (std::size_t k = 0; k < res.trajectory.t.size(); ++k)
        EXPECT_GE(res.trajectory.samples[k].y[0], k == 0 ? 0.0 : 300.0 + R + r - 1e-9) << "t " << res.trajectory.t[k];
}

// The book-code preset (overlap tolerance 1 m): the book's step meets the obstacles on
// the shell r + R + 1 m; a reference that made contact on the surface instead would be
// late by ~1 m / |v| at every obstacle impact. First impacts of 200 particles (the book's
// scheme, dt 0.1 s, double) against the reference with the scene's law and against one
// with the tolerance removed: measured mean |dt| 0.0373 s against 0.0783 s (with all
// 1000 particles, float: 0.053 s against 0.110 s).
TEST(ReferenceContactLaw, BookCodeFirstImpactsMatchTheShell) {
    const Scene sc = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/book-code.toml",
                                     {"run.scalar=\"double\"", "particles.count=200"});
    const Plan<double> plan = compile_plan<double>(sc);
    Trajectory sim;
    const RunOutcome run = run_simulation<double>(plan, RunOptions{1, true}, collect_into<double>(sim));
    sim.events = run.events;
    Plan<double> surface = plan;
    std::fill(surface.obstacles.tolerance.begin(), surface.obstacles.tolerance.end(), 0.0);
    const ReferenceOptions o = options_for(ReferenceSolver::cvode_adams);
    const EventMatch shell = match_events(sim, integrate_reference(plan, sim.t, o).trajectory, 200);
    const EventMatch bare = match_events(sim, integrate_reference(surface, sim.t, o).trajectory, 200);
    std::printf("[measured] book-code first impacts: mean |dt| %.4g s with the shell, %.4g s on the surface; "
                "target mismatches %zu, %zu\n",
                shell.first_impact_time_error_mean, bare.first_impact_time_error_mean, shell.first_target_mismatches,
                bare.first_target_mismatches);
    EXPECT_EQ(shell.particles_matched, 200u);
    EXPECT_LT(shell.first_impact_time_error_mean, 0.6 * bare.first_impact_time_error_mean);
}

// x wraps at constant velocity; y wraps in free fall (wrap_y, no ground).
TEST_P(Events, Wrap) {
    Scene sc = bare_scene();
    sc.world.wrap_x = true;
    sc.world.wrap_y = true;
    sc.particle.push_back(particle_at(1000.0, 400.0, 12.0, 0.0));  // reaches x = 1024 at t = 2
    sc.particle.push_back(particle_at(50.0, 10.0, 0.0, 0.0));      // falls through y = 0
    sc.gravity = GravityDef{};
    sc.gravity->acceleration = {0.0, -9.8};
    const Plan<double> plan = compile_plan<double>(sc);
    const ReferenceResult res = integrate_reference(plan, uniform_sample_times(3.0, 0.05), options_for(GetParam()));
    const double t_y = std::sqrt(2.0 * 10.0 / 9.8);  // y = 0 reached
    int wraps0 = 0, wraps1 = 0;
    double t_x = 2.0;  // the x wrap as found: a sample at it or after is wrapped
    // The x wrap falls on a sample time. CVODE finds it exactly; GSL's steps pass the
    // samples (dense output) and locate it like any crossing, to its 1e-13 s tolerance.
    const double x_wrap_tolerance = GetParam() == ReferenceSolver::gsl_rk8pd ? 2e-13 : 1e-14;
    for (const ImpactEvent& e : res.trajectory.events) {
        ASSERT_EQ(e.kind, EventKind::wrap);
        EXPECT_EQ(e.target, -1);
        // Measured: x wrap exact (adams), 5.0e-14 s late (gsl); y wrap 7e-16 s (adams),
        // 5.0e-14 s (gsl).
        if (e.id == 0) { ++wraps0; t_x = e.t; EXPECT_NEAR(e.t, 2.0, x_wrap_tolerance); EXPECT_EQ(e.vn_in, 12.0); }
        if (e.id == 1) { ++wraps1; EXPECT_NEAR(e.t, t_y, 5e-13); }
        std::printf("[measured] wrap %s: particle %zu at %.17g s\n", to_string(GetParam()), e.id, e.t);
    }
    EXPECT_EQ(wraps0, 1);
    EXPECT_EQ(wraps1, 1);
    EXPECT_EQ(res.stats.restarts_wrap, 2);  // each wrap restarts the solver, counted as such
    EXPECT_EQ(res.stats.restarts_ground + res.stats.restarts_obstacle + res.stats.restarts_unchanged, 0);
    double err = 0.0;
    for (std::size_t k = 0; k < res.trajectory.t.size(); ++k) {
        const double t = res.trajectory.t[k];
        const State<double>& s = res.trajectory.samples[k];
        const double x0 = t < t_x ? 1000.0 + 12.0 * t : 12.0 * (t - 2.0);
        const double y1 = t < t_y ? 10.0 - 4.9 * t * t : 768.0 + 10.0 - 4.9 * t * t;
        err = std::max({err, std::fabs(s.x[0] - x0), std::fabs(s.y[1] - y1)});
    }
    std::printf("[measured] wrap %s: position error %.3e m\n", to_string(GetParam()), err);
    EXPECT_LT(err, 1e-11);  // measured 1.1e-13 m (adams), 6.0e-13 m (gsl)
    if (GetParam() == ReferenceSolver::gsl_rk8pd) {
        // With every sample ending a step, GSL's step ends on the x wrap: found exactly,
        // as before the dense output.
        ReferenceOptions o = options_for(GetParam());
        o.dense_output = false;
        const ReferenceResult cut = integrate_reference(plan, uniform_sample_times(3.0, 0.05), o);
        int x_wraps = 0;
        for (const ImpactEvent& e : cut.trajectory.events)
            if (e.id == 0) {
                ++x_wraps;
                EXPECT_NEAR(e.t, 2.0, 1e-14);
            }
        EXPECT_EQ(x_wraps, 1);
    }
}

// A particle released at rest on an obstacle, 0.05 rad from the top, no drag: it slides
// on the circle (the reaction keeps it there) and lifts off where the reaction vanishes,
// cos(theta_L) = (2/3) cos(theta0) (energy: v² = 2 g rho (cos theta0 - cos theta);
// lift-off: g cos theta = v² / rho). After that it flies freely with the horizontal
// velocity it left with, v_L cos(theta_L), v_L² = 2 g rho cos(theta0) / 3: the final vx
// measures where it lifted off. Energy is conserved throughout; it never sinks.
TEST_P(Events, SlidesOffAnObstacleAndLiftsOffWhereTheReactionVanishes) {
    const double R = 20.0, r = 0.1, rho = R + r, th0 = 0.05, g = 9.8;
    const double cx = 500.0, cy = 300.0;
    Scene sc = bare_scene();
    sc.particle.push_back(particle_at(cx + rho * std::sin(th0), cy + rho * std::cos(th0)));
    sc.obstacle.push_back(obstacle_at(cx, cy, R, kInf, 0.6));
    sc.gravity = GravityDef{};
    const Plan<double> plan = compile_plan<double>(sc);
    const ReferenceResult res = integrate_reference(plan, uniform_sample_times(6.0, 0.01), options_for(GetParam()));
    const double cos_lift = 2.0 / 3.0 * std::cos(th0);
    const double vx_free = std::sqrt(2.0 * g * rho * std::cos(th0) / 3.0) * cos_lift;
    const double e0 = g * plan.initial.y[0];
    double energy_err = 0.0, min_gap = kInf;
    for (const State<double>& s : res.trajectory.samples) {
        min_gap = std::min(min_gap, std::hypot(s.x[0] - cx, s.y[0] - cy) - rho);
        energy_err = std::max(energy_err, std::fabs(0.5 * (s.vx[0] * s.vx[0] + s.vy[0] * s.vy[0]) + g * s.y[0] - e0));
    }
    const double vx_end = res.trajectory.samples.back().vx[0];
    std::printf("[measured] obstacle slide %s: relative energy error %.3e, min gap %.3e m, final vx %.15f, "
                "predicted %.15f (error %.3e m/s)\n",
                to_string(GetParam()), energy_err / e0, min_gap, vx_end, vx_free, vx_end - vx_free);
    EXPECT_TRUE(res.trajectory.events.empty());  // no impact: it starts at rest on the surface
    EXPECT_GT(min_gap, -1e-9);  // never sinks; measured -1.6e-11 m (adams), -1.1e-14 m (gsl)
    EXPECT_LT(energy_err / e0, 5e-10);           // measured 3.7e-11 (adams), 4.3e-16 (gsl)
    EXPECT_NEAR(vx_end, vx_free, 1e-7);          // measured 8.2e-9 (adams), 4.3e-14 (gsl) m/s
    EXPECT_GT(res.trajectory.samples.back().y[0], cy + rho * cos_lift - 1000.0);  // fell freely, finite
}

// The wind pushes a particle resting on the ground into the wedge under an obstacle that
// touches the ground. It ends at rest in the corner, exactly on both surfaces, after a
// finite number of ever smaller impacts (no event storm, no sinking).
TEST_P(Events, ComesToRestInACorner) {
    Scene sc = bare_scene();
    sc.particle.push_back(particle_at(480.0, 100.1));  // at rest on the ground
    sc.obstacle.push_back(obstacle_at(500.0, 120.0, 20.0, 100.0, 0.6));  // touches y = 100
    sc.gravity = GravityDef{};
    sc.drag = DragDef{};
    sc.wind = WindDef{};
    sc.ground = GroundDef{100.0, 0.6};
    const Plan<double> plan = compile_plan<double>(sc);
    const ReferenceResult res = integrate_reference(plan, uniform_sample_times(60.0, 0.1), options_for(GetParam()));
    const State<double>& end = res.trajectory.samples.back();
    const double corner_x = 500.0 - std::sqrt(20.1 * 20.1 - 19.9 * 19.9);
    std::printf("[measured] corner %s: %zu events, end (%.12f, %.12f) v (%.3e, %.3e), corner x %.12f\n",
                to_string(GetParam()), res.trajectory.events.size(), end.x[0], end.y[0], end.vx[0], end.vy[0], corner_x);
    EXPECT_NEAR(end.x[0], corner_x, 1e-9);
    EXPECT_NEAR(end.y[0], 100.1, 1e-12);
    EXPECT_EQ(end.vx[0], 0.0);
    EXPECT_EQ(end.vy[0], 0.0);
    EXPECT_LT(res.trajectory.events.size(), 1000u);
    for (const State<double>& s : res.trajectory.samples) {
        ASSERT_GE(s.y[0] - 100.1, -1e-12);
        ASSERT_GE(std::hypot(s.x[0] - 500.0, s.y[0] - 120.0) - 20.1, -1e-9);
    }
}

// Both presets: at every sample, no particle is inside an obstacle or below the ground
// (they all spawn well outside; on book-code every obstacle contact starts on the 1 m
// shell and moves the particle in to touching, never past it). What remains is the drift
// of a particle sliding on an obstacle (the reaction holds it on the circle only to the
// solver's tolerance): on book-code (e = 0.2, many slides) measured -1.7e-10 m (adams)
// and -2.0e-9 m (gsl; -2.8e-9 m before the shell was modelled), on book-text -3.2e-11 m
// and 0.
TEST_P(Events, BookScenesNeverSink) {
    const Scene code = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/book-code.toml",
                                       {"run.scalar=\"double\"", "particles.count=40"});
    const std::pair<Scene, double> cases[] = {{testing::book_text_scene(40), -1e-9}, {code, -1e-8}};
    for (const auto& [sc, bound] : cases) {
        const Plan<double> plan = compile_plan<double>(sc);
        const ReferenceResult res = integrate_reference(plan, uniform_sample_times(30.0, 0.1), options_for(GetParam()));
        double worst = kInf;
        for (const State<double>& s : res.trajectory.samples) {
            for (std::size_t i = 0; i < s.size(); ++i) {
                worst = std::min(worst, s.y[i] - (plan.ground->y + 0.1));
                for (std::size_t k = 0; k < plan.obstacles.size(); ++k)
                    worst = std::min(worst, std::hypot(s.x[i] - plan.obstacles.cx[k], s.y[i] - plan.obstacles.cy[k]) -
                                                (plan.obstacles.radius[k] + 0.1));
            }
        }
        std::printf("[measured] %s %s: smallest gap at a sample %.3e m, %zu events\n", sc.source.c_str(),
                    to_string(GetParam()), worst, res.trajectory.events.size());
        EXPECT_GT(worst, bound) << sc.source;
    }
}

INSTANTIATE_TEST_SUITE_P(Solvers, Events, ::testing::Values(ReferenceSolver::cvode_adams, ReferenceSolver::gsl_rk8pd),
                         [](const ::testing::TestParamInfo<ReferenceSolver>& p) { return std::string(to_string(p.param)); });

}  // namespace
}  // namespace eulerlab
