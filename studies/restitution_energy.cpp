#include "studies/restitution_energy.h"

#include <algorithm>
#include <cmath>

#include "sim/plan.h"
#include "sim/step.h"
#include "sim/world.h"
#include "studies/study_files.h"

namespace eulerlab {

namespace {

using study_files::num;

constexpr double G = 100.0, r = 0.1, g = 9.8, Yc = G + r, drop = 10.0;
constexpr int phases = 16;

double energy(const World<double>& w) {
    const double vx = w.state.vx[0], vy = w.state.vy[0];
    return 0.5 * (vx * vx + vy * vy) + g * (w.state.y[0] - Yc);
}

// (E - E0)/E0 at the highest sample since the last contact, at t_end; and the bounces.
std::pair<double, std::size_t> run_phase(const EnergyEnsemble& c, double dt, double t_end, int k) {
    Scene s = bare_scene("restitution energy");
    s.run.integrator = c.integrator;
    s.run.collisions = c.collisions;
    s.run.response = c.response;
    s.run.dt = dt;
    s.run.t_end = t_end;
    add_particle(s, {512.0, Yc + drop}, {0.0, -double(k) * g * dt / double(phases)});
    s.gravity = GravityDef{{0.0, -g}};
    s.ground = GroundDef{G, 1.0};
    const Plan<double> plan = compile_plan<double>(s);
    World<double> w = make_world(plan, true);
    const double e0 = energy(w);
    double top_y = -INFINITY, top_e = e0;
    std::size_t seen = 0;
    for (long long n = 0, steps = std::llround(t_end / dt); n < steps; ++n) {
        step(w);
        if (w.events.size() != seen) {
            seen = w.events.size();
            top_y = -INFINITY;
            continue;
        }
        if (w.state.y[0] > top_y) {
            top_y = w.state.y[0];
            top_e = energy(w);
        }
    }
    return {top_e / e0 - 1.0, w.events.size()};
}

std::string tag(const EnergyEnsemble& e) {
    return std::string(to_string(e.integrator)) + "_" + to_string(e.collisions) + "_" + to_string(e.response);
}

}  // namespace

std::string EnergyEnsemble::label() const {
    return std::string(to_string(integrator)) + "/" + to_string(collisions) + "/" + to_string(response);
}

std::vector<EnergyEnsemble> energy_ensembles(double dt, double t_end, Sweep& sweep) {
    std::vector<EnergyEnsemble> out;
    out.push_back({IntegratorKind::book, CollisionMode::discrete, ResponseMode::force, {}});
    for (IntegratorKind k : {IntegratorKind::euler, IntegratorKind::symplectic, IntegratorKind::heun, IntegratorKind::rk4}) {
        out.push_back({k, CollisionMode::discrete, ResponseMode::force, {}});
        for (CollisionMode m : {CollisionMode::discrete, CollisionMode::swept, CollisionMode::split})
            out.push_back({k, m, ResponseMode::impulse, {}});
    }
    return sweep.map<EnergyEnsemble>(out.size(), [&](std::size_t i) {
        EnergyEnsemble e = out[i];
        e.fewest_bounces = ~std::size_t(0);
        for (int k = 0; k < phases; ++k) {
            const auto [change, bounces] = run_phase(e, dt, t_end, k);
            e.change.push_back(change);
            e.fewest_bounces = std::min(e.fewest_bounces, bounces);
        }
        std::vector<double> v = e.change;
        std::sort(v.begin(), v.end());
        e.min = v.front();
        e.max = v.back();
        e.median = 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
        return e;
    });
}

void write_energy_ensembles(std::FILE* summary, std::FILE* per_phase, const std::vector<EnergyEnsemble>& es) {
    std::fputs("index,label,min,median,max,abs_max,fewest_bounces\n", summary);
    std::fputs("label,phase,change\n", per_phase);
    for (std::size_t i = 0; i < es.size(); ++i) {
        const EnergyEnsemble& e = es[i];
        const double worst = std::max(std::fabs(e.min), std::fabs(e.max));
        std::fprintf(summary, "%zu,%s,%s,%s,%s,%s,%zu\n", i, e.label().c_str(), num(e.min).c_str(),
                     num(e.median).c_str(), num(e.max).c_str(), num(worst).c_str(), e.fewest_bounces);
        for (std::size_t k = 0; k < e.change.size(); ++k)
            std::fprintf(per_phase, "%s,%zu,%s\n", e.label().c_str(), k, num(e.change[k]).c_str());
    }
}

void add_energy_ensemble_figures(StudySummary& s, const std::vector<EnergyEnsemble>& es) {
    for (const EnergyEnsemble& e : es) {
        const std::string where = " of (E - E0)/E0, KE + PE at the top of the last arc, over 16 impact phases (" +
                                  e.label() + ", e = 1, 10 m drop, dt = 0.01 s, 300 s)";
        s.add("energy_e1_" + tag(e) + "_min", e.min, "1", "minimum" + where);
        s.add("energy_e1_" + tag(e) + "_median", e.median, "1", "median" + where);
        s.add("energy_e1_" + tag(e) + "_max", e.max, "1", "maximum" + where);
    }
}

std::string energy_ensemble_finding(const StudySummary& s) {
    auto range = [&](const std::string& t) {
        return s.text("energy_e1_" + t + "_min") + " ... " + s.text("energy_e1_" + t + "_max");
    };
    return "At e = 1 (dt = 0.01 s, about 100 bounces, the impact at 16 phases of the step) the energy changes by " +
           range("book_discrete_force") + " with the book's scheme, " + range("symplectic_swept_impulse") +
           " with semi-implicit Euler and swept impulses, " + range("rk4_swept_impulse") +
           " with RK4 and swept impulses (relative, min ... max over the phases); with split contacts heun keeps it "
           "to " + range("heun_split_impulse") + " and RK4 to " + range("rk4_split_impulse") +
           " (both exact for constant acceleration), while the Euler family drifts (semi-implicit Euler " +
           range("symplectic_split_impulse") + ", explicit Euler " + range("euler_split_impulse") + ").";
}

}  // namespace eulerlab
