#include "studies/cost_presets.h"

#include <algorithm>
#include <cmath>

#include "reference/compare.h"
#include "reference/reference.h"
#include "sim/plan.h"
#include "sim/scene_toml.h"
#include "studies/archive_types.h"
#include "studies/cost_bounce.h"
#include "studies/gnuplot.h"
#include "studies/study_files.h"
#include "studies/tune.h"
#include "studies/work_cost.h"

namespace eulerlab {

namespace {

using study_files::num;

constexpr double sample_dt = 0.1;  // s

struct Size {
    std::size_t particles;
    std::vector<int> ks;
    int repeats;
    double min_seconds;
};

Size size_for(bool quick) {
    if (quick) return {6, {1, 2, 5, 10, 20, 50}, 2, 0.005};
    return {30, {1, 2, 5, 10, 20, 50, 100, 200}, 3, 0.01};
}

struct Mode {
    IntegratorKind k;
    CollisionMode c;
};

std::vector<Mode> modes() {
    std::vector<Mode> out{{IntegratorKind::book, CollisionMode::discrete}};
    for (IntegratorKind k : {IntegratorKind::symplectic, IntegratorKind::heun, IntegratorKind::rk4})
        for (CollisionMode c : {CollisionMode::discrete, CollisionMode::swept, CollisionMode::split}) out.push_back({k, c});
    return out;
}

std::string g3(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return b;
}

std::string figure_name(const std::string& preset) {
    std::string s = preset;
    std::replace(s.begin(), s.end(), '-', '_');
    return s;
}

Scene preset_base(const std::string& name, const Size& z) {
    Scene base = with_first_particles(load_scene_file(scenes_source_dir() + "/" + name + ".toml"), z.particles);
    base.run.scalar = ScalarKind::f64;
    return base;
}

}  // namespace

std::vector<PresetPoint> preset_work_precision(bool quick, Sweep& sweep) {
    const Size z = size_for(quick);
    const std::vector<std::string> names{"book-code", "book-text"};
    std::vector<Scene> bases;
    for (const std::string& name : names) bases.push_back(preset_base(name, z));
    // Every shard needs both references: each run is compared with its preset's.
    const std::vector<PresetTruth> truths = sweep.map<PresetTruth>(names.size(), [&](std::size_t i) {
        const Plan<double> ref_plan = compile_plan<double>(bases[i]);
        const std::vector<double> times = uniform_sample_times(bases[i].run.t_end, sample_dt);
        const ReferenceOptions o;
        ReferenceResult r = integrate_reference(ref_plan, times, o);
        PresetTruth t;
        t.floor = 10.0 * reference_error_estimate(ref_plan, times, o, r).max_position_error;
        t.trajectory = std::move(r.trajectory);
        return t;
    }, Share::every_shard);
    std::vector<PresetPoint> pts;
    std::vector<Plan<double>> plans;
    std::vector<std::size_t> preset_of;
    std::vector<int> every;
    for (std::size_t i = 0; i < names.size(); ++i)
        for (const Mode& m : modes())
            for (int k : z.ks) {
                Scene s = bases[i];
                s.run.integrator = m.k;
                s.run.collisions = m.c;
                s.run.response = m.k == IntegratorKind::book ? ResponseMode::force : ResponseMode::impulse;
                s.run.dt = sample_dt / k;
                plans.push_back(compile_plan<double>(s));
                preset_of.push_back(i);
                every.push_back(k);
                PresetPoint p;
                p.preset = names[i];
                p.particles = plans.back().initial.size();
                p.integrator = to_string(m.k);
                p.collisions = to_string(m.c);
                p.dt = s.run.dt;
                p.floor = truths[i].floor;
                p.work = fixed_step_work(plans.back());
                p.time = INFINITY;
                pts.push_back(p);
            }
    // p.time holds the error run's own timing until the timed rounds (sampled_error).
    pts = sweep.map<PresetPoint>(pts.size(), [&](std::size_t j) {
        PresetPoint p = pts[j];
        const TrajectoryError e = sampled_error(plans[j], every[j], truths[preset_of[j]].trajectory, plans[j].world,
                                                p.stable, z.min_seconds, &p.time);
        p.error = e.max_position_error;
        p.rms = e.rms_position_error;
        return p;
    });
    std::vector<double> first;
    for (const PresetPoint& p : pts) first.push_back(p.time);
    const std::vector<double> times = interleaved_min_times(plans, z.repeats, z.min_seconds, sweep, first);
    for (std::size_t i = 0; i < pts.size(); ++i) pts[i].time = times[i];
    return pts;
}

void write_preset_work(std::FILE* f, const std::vector<PresetPoint>& pts) {
    std::fputs("preset,integrator,collisions,label,dt,work_wu,error,rms,bound,resolved,stable,time_measured_s\n", f);
    for (const PresetPoint& p : pts) {
        const bool resolved = p.stable && p.error >= p.floor;
        std::fprintf(f, "%s,%s,%s,%s,%s,%s,%s,%s,%s,%d,%d,%s\n", p.preset.c_str(), p.integrator.c_str(),
                     p.collisions.c_str(), p.label().c_str(), num(p.dt).c_str(), num(p.work).c_str(),
                     num(resolved ? p.error : NAN).c_str(), num(p.stable ? p.rms : NAN).c_str(),
                     num(resolved ? NAN : p.floor).c_str(), int(resolved), int(p.stable), num(p.time).c_str());
    }
}

void add_preset_figures(StudySummary& s, const std::vector<PresetPoint>& pts) {
    for (const char* preset : {"book-code", "book-text"}) {
        const std::string p = figure_name(preset);
        for (const char* c : {"swept", "split"}) {
            double best = NAN;
            for (const PresetPoint& q : pts)
                if (q.preset == preset && q.collisions == c && q.stable && !(std::max(q.error, q.floor) >= best))
                    best = std::max(q.error, q.floor);
            s.add("preset_best_error_" + std::string(c) + "_" + p, best, "m",
                  std::string(preset) + ": the smallest max position error of any integrator with " + c +
                      " contacts in the cost study's sweep (double; not below 10x the reference's estimate)");
        }
        for (const double target : {1.0, 0.1}) {
            const PresetPoint* best = nullptr;
            for (const PresetPoint& q : pts)
                if (q.preset == preset && q.stable && q.error <= target && (!best || q.work < best->work)) best = &q;
            s.extra["preset_cheapest_" + std::string(target < 0.5 ? "0p1m_" : "1m_") + p] =
                best ? best->label() + " at dt = " + g3(best->dt) + " s (" + g3(best->error) + " m, " +
                           g3(best->work) + " wu per particle per simulated second) (measured: " +
                           g3(best->time * 1e6) + " us of CPU)"
                     : std::string("none in the sweep");
        }
    }
}

}  // namespace eulerlab
