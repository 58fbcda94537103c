#include "studies/cost_bounce.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "reference/compare.h"
#include "reference/reference.h"
#include "sim/plan.h"
#include "sim/rng.h"
#include "studies/archive_types.h"
#include "studies/sim_runs.h"
#include "studies/study_files.h"
#include "studies/work_cost.h"

namespace eulerlab {

namespace {

using study_files::num;

constexpr double sample_dt = 0.1;  // s
constexpr double ground_y = 100.0, e = 0.6;

struct Size {
    int particles;
    double t_end;
    std::vector<int> ks;
    int repeats;
    double min_seconds;
};

Size size_for(bool quick) {
    if (quick) return {20, 3.0, {1, 2, 5, 10, 20, 50, 100}, 2, 0.005};
    return {50, 5.0, {1, 2, 4, 5, 10, 20, 25, 50, 100, 200, 500}, 3, 0.01};
}

Scene bounce_scene(const Size& z, std::uint64_t seed) {
    Scene s = bare_scene("cost study, bounces");
    s.run.t_end = z.t_end;
    s.gravity = GravityDef{};
    s.drag = DragDef{};
    s.ground = GroundDef{ground_y, e};
    Rng rng = make_rng(seed + 1, RngStream::study);  // a stream apart from the drag-fall scene's
    for (int i = 0; i < z.particles; ++i) {
        const double x = rng.uniform_real(412.0, 612.0), y = rng.uniform_real(105.1, 115.1);
        const double vx = rng.uniform_real(-5.0, 5.0), vy = rng.uniform_real(-5.0, 5.0);
        add_particle(s, {x, y}, {vx, vy});
    }
    return s;
}

struct Mode {
    IntegratorKind k;
    CollisionMode c;
};

std::vector<Mode> modes() {
    std::vector<Mode> out{{IntegratorKind::book, CollisionMode::discrete}};
    for (IntegratorKind k : {IntegratorKind::euler, IntegratorKind::symplectic, IntegratorKind::heun, IntegratorKind::rk4})
        for (CollisionMode c : {CollisionMode::discrete, CollisionMode::swept, CollisionMode::split}) out.push_back({k, c});
    return out;
}

std::string tag(const BouncePoint& p) { return p.integrator + "_" + p.collisions; }

}  // namespace

std::vector<BouncePoint> bounce_work_precision(bool quick, std::uint64_t seed, Sweep& sweep) {
    const Size z = size_for(quick);
    const Scene base = bounce_scene(z, seed);
    const Plan<double> ref_plan = compile_plan<double>(base);
    const std::vector<double> times = uniform_sample_times(z.t_end, sample_dt);
    ReferenceOptions o;
    o.rtol = o.atol = 1e-12;
    const PresetTruth truth = sweep.map<PresetTruth>(1, [&](std::size_t) {
        PresetTruth t;
        ReferenceResult r = integrate_reference(ref_plan, times, o);
        t.floor = 10.0 * reference_error_estimate(ref_plan, times, o, r).max_position_error;
        t.trajectory = std::move(r.trajectory);
        return t;
    }, Share::every_shard)[0];
    std::vector<BouncePoint> pts;
    std::vector<Plan<double>> plans;
    std::vector<int> every;
    for (const Mode& m : modes())
        for (int k : z.ks) {
            Scene s = base;
            s.run.integrator = m.k;
            s.run.collisions = m.c;
            s.run.dt = sample_dt / k;
            plans.push_back(compile_plan<double>(s));
            every.push_back(k);
            BouncePoint p;
            p.integrator = to_string(m.k);
            p.collisions = to_string(m.c);
            p.dt = s.run.dt;
            p.floor = truth.floor;
            p.work = fixed_step_work(plans.back());
            p.time = INFINITY;
            pts.push_back(p);
        }
    // p.time holds the error run's own timing until the timed rounds (sampled_error).
    pts = sweep.map<BouncePoint>(pts.size(), [&](std::size_t i) {
        BouncePoint p = pts[i];
        p.error = sampled_error(plans[i], every[i], truth.trajectory, ref_plan.world, p.stable, z.min_seconds, &p.time)
                      .max_position_error;
        return p;
    });
    std::vector<double> first;
    for (const BouncePoint& p : pts) first.push_back(p.time);
    const std::vector<double> cpu = interleaved_min_times(plans, z.repeats, z.min_seconds, sweep, first);
    for (std::size_t i = 0; i < pts.size(); ++i) pts[i].time = cpu[i];
    return pts;
}

TrajectoryError sampled_error(const Plan<double>& plan, long long every, const Trajectory& truth, const WorldDef& world,
                              bool& stable, double min_seconds, double* first_time) {
    double stepping = 0.0;
    const sim_runs::Sampled r = sim_runs::sampled_run(plan, every, first_time ? &stepping : nullptr);
    stable = !r.bad && r.traj.t.size() == truth.t.size();
    if (first_time)
        *first_time = stable && stepping >= min_seconds
                          ? stepping / (double(plan.initial.size()) * plan.run.t_end)
                          : NAN;
    if (stable) return compare_trajectories(r.traj, truth, world);
    return {NAN, NAN, NAN, NAN, 0};
}

std::vector<double> interleaved_min_times(const std::vector<Plan<double>>& plans, int repeats, double min_seconds,
                                          Sweep& sweep, const std::vector<double>& first_time) {
    const std::size_t n = plans.size();
    // Item rep * n + i: plan i in round rep (item i of round 0 lands on the shard that ran
    // item i of the error sweep, which took first_time[i]).
    const std::vector<double> t = sweep.map<double>(std::size_t(std::max(repeats, 0)) * n, [&](std::size_t j) {
        if (j < first_time.size() && std::isfinite(first_time[j])) return first_time[j];
        const Plan<double>& plan = plans[j % n];
        const double per = double(plan.initial.size()) * plan.run.t_end;
        return sim_runs::timed_run(plan, min_seconds).seconds / per;
    });
    std::vector<double> out(n, INFINITY);
    for (std::size_t j = 0; j < t.size(); ++j) out[j % n] = std::min(out[j % n], t[j]);
    return out;
}

void write_bounce_work(std::FILE* f, const std::vector<BouncePoint>& pts) {
    std::fputs("integrator,collisions,label,dt,work_wu,error,bound,resolved,stable,time_measured_s\n", f);
    for (const BouncePoint& p : pts) {
        const bool resolved = p.stable && p.error >= p.floor;
        std::fprintf(f, "%s,%s,%s,%s,%s,%s,%s,%d,%d,%s\n", p.integrator.c_str(), p.collisions.c_str(),
                     p.label().c_str(), num(p.dt).c_str(), num(p.work).c_str(), num(resolved ? p.error : NAN).c_str(),
                     num(resolved ? NAN : p.floor).c_str(), int(resolved), int(p.stable), num(p.time).c_str());
    }
}

void add_bounce_figures(StudySummary& s, const std::vector<BouncePoint>& pts) {
    // The point of configuration t with the least counted work within the target (nullptr:
    // none in the sweep).
    auto cheapest_of = [&](const std::string& t, double target) {
        const BouncePoint* best = nullptr;
        for (const BouncePoint& q : pts)
            if ((t.empty() || tag(q) == t) && q.stable && q.error <= target && (!best || q.work < best->work)) best = &q;
        return best;
    };
    for (const double target : {1e-3, 1e-2}) {
        const std::string at = target < 5e-3 ? "1mm" : "1cm";
        std::vector<std::string> done;
        for (const BouncePoint& p : pts) {
            if (std::find(done.begin(), done.end(), tag(p)) != done.end()) continue;
            done.push_back(tag(p));
            const BouncePoint* best = cheapest_of(tag(p), target);
            const std::string what = " of " + p.label() + " reaching " + num(target) +
                                     " m max position error on the bouncing drops (NaN: none in the sweep)";
            s.add("bounce_dt_at_" + at + "_" + tag(p), best ? best->dt : NAN, "s", "dt of the cheapest point" + what);
            s.add("bounce_work_at_" + at + "_" + tag(p), best ? best->work : NAN, "wu",
                  "counted work per particle per simulated second of the cheapest point" + what);
            s.add("bounce_time_at_" + at + "_" + tag(p) + "_measured_s", best ? best->time : NAN, "s",
                  "measured CPU time per particle per simulated second of that point (reported, not decided on)");
        }
        if (const BouncePoint* c = cheapest_of("", target))
            s.extra["bounce_cheapest_" + at] = c->label() + " at dt = " + num(c->dt) + " s";
    }
    // Equal accuracy: semi-implicit Euler's most accurate swept point against the cheapest
    // split RK4 point that is at least as accurate.
    const BouncePoint* a = nullptr;
    for (const BouncePoint& q : pts)
        if (tag(q) == "symplectic_swept" && q.stable && (!a || q.error < a->error)) a = &q;
    const BouncePoint* b = a ? cheapest_of("rk4_split", a->error) : nullptr;
    s.add("bounce_work_ratio_symplectic_swept_best_vs_rk4_split", a && b ? a->work / b->work : NAN, "1",
          "counted work of semi-implicit Euler with swept contacts at its most accurate dt in the sweep over that of "
          "RK4 with split contacts at its cheapest dt that is at least as accurate");
    s.add("bounce_time_ratio_symplectic_swept_best_vs_rk4_split_measured_ratio", a && b ? a->time / b->time : NAN, "1",
          "the same two points' measured CPU times (a ratio within one run; reported, not decided on)");
    if (a) s.extra["bounce_symplectic_swept_best_error_m"] = a->error;
}

}  // namespace eulerlab
