#include "studies/timestep_budget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sim/drag_scale.h"
#include "studies/fit.h"

namespace eulerlab {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::string g3(double v) {
    if (std::isnan(v)) return "-";
    if (std::isinf(v)) return "none";
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return b;
}

std::string tol_text(double t) { return t >= 1.0 ? g3(t) + " m" : t >= 0.01 ? g3(t * 100) + " cm" : g3(t * 1000) + " mm"; }

// "1m", "1cm", "1mm": in column names.
std::string tol_tag(double t) {
    std::string s = tol_text(t);
    s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
    return s;
}

std::string label(const BudgetLine& l) {
    std::string s = to_string(l.integrator);
    if (l.collisions != CollisionMode::discrete) s += std::string("/") + to_string(l.collisions);
    return s + "/" + to_string(l.scalar);
}

}  // namespace

double stability_interval(IntegratorKind k) {
    switch (k) {
        case IntegratorKind::book:
        case IntegratorKind::euler:
        case IntegratorKind::symplectic:
        case IntegratorKind::heun: return 2.0;
        // The real root of 1 + z + z²/2 + z³/6 + z⁴/24 = -1 (|R(z)| = 1 on the negative axis).
        case IntegratorKind::rk4: return 2.785293563405282;
        default: return inf;
    }
}

double stability_dt(const Plan<double>& plan, IntegratorKind k, double v_max) {
    const double interval = stability_interval(k);
    const AeroDrag<double> air = aero_drag(plan);
    if (!std::isfinite(interval) || !air.present) return inf;
    const double q = v_max + std::hypot(air.wx, air.wy);
    double best = inf;
    for (std::size_t i = 0; i < plan.particle_count(); ++i)
        best = std::min(best, interval * plan.props.mass[i] / (2.0 * drag_constant_of(plan, air, i) * q));
    return best;
}

AccuracyFit fit_accuracy(const std::vector<std::pair<double, double>>& dt_error) {
    AccuracyFit f;
    std::vector<double> dts, errs;
    for (const auto& [dt, err] : dt_error) {
        if (!(std::isfinite(err) && err > 0.0 && dt > 0.0)) continue;
        dts.push_back(dt);
        errs.push_back(err);
    }
    f.points = int(dts.size());
    if (f.points < 2) return f;
    const fit::Power pw = fit::power(dts, errs);
    if (!std::isfinite(pw.p)) return f;  // every dt equal
    f.p = pw.p;
    f.c = pw.c;
    // Every integrator here is of order 1 or more; a pilot slope below half of that is a
    // pilot outside the asymptotic range (at a rounding floor, or a chaotic scene's error
    // at its saturation), and extrapolating it gives nonsense (slope 0.24 put float Heun's
    // 1 mm budget at 2e-21 s).
    f.converges = f.p >= min_converged_order;
    return f;
}

double accuracy_dt(const AccuracyFit& fit, double tolerance) {
    return fit.converges ? std::pow(tolerance / fit.c, 1.0 / fit.p) : NAN;
}

BudgetLine budget_line(IntegratorKind k, CollisionMode m, ScalarKind x, double stability, double tunnelling,
                       const std::vector<std::pair<double, double>>& pilot, const std::vector<double>& tolerances) {
    BudgetLine l{k, m, x, stability, tunnelling, fit_accuracy(pilot), {}, {}, {}};
    // Without convergence but with every pilot error within the tolerance (e.g. at
    // round-off), the pilot's largest dt is known to meet it: a lower bound.
    double all_within = 0.0, worst = 0.0;
    for (const auto& [dt, err] : pilot) {
        all_within = std::max(all_within, dt);
        worst = std::isfinite(err) ? std::max(worst, err) : inf;
    }
    for (double tol : tolerances) {
        const bool bound = !l.fit.converges && l.fit.points >= 2 && worst <= tol;
        const double acc = bound ? all_within : accuracy_dt(l.fit, tol);
        l.accuracy.push_back(acc);
        const double lim = std::min(stability, tunnelling);
        if (std::isnan(acc)) {
            l.smallest.push_back(NAN);
            l.limit.push_back("unknown");
        } else {
            l.smallest.push_back(std::min(lim, acc));
            l.limit.push_back(acc <= lim ? (bound ? "accuracy, at least" : "accuracy")
                                         : stability <= tunnelling ? "stability" : "tunnelling");
        }
    }
    return l;
}

namespace {

std::vector<std::string> head_of(const TimestepBudget& b) {
    std::vector<std::string> h{"configuration", "stability dt", "tunnelling dt", "p", "C"};
    for (double t : b.tolerances) h.push_back("accuracy dt at " + tol_text(t));
    for (double t : b.tolerances) h.push_back("budget dt at " + tol_text(t));
    return h;
}

std::vector<std::string> cells_of(const BudgetLine& l) {
    std::vector<std::string> c{label(l), g3(l.stability), g3(l.tunnelling), l.fit.points >= 2 ? g3(l.fit.p) : "-",
                               l.fit.points >= 2 ? g3(l.fit.c) : "-"};
    for (double a : l.accuracy) c.push_back(g3(a));
    for (std::size_t i = 0; i < l.smallest.size(); ++i)
        c.push_back(std::isnan(l.smallest[i]) ? "unknown" : g3(l.smallest[i]) + " (" + l.limit[i] + ")");
    return c;
}

std::string legend_of(const TimestepBudget& b) {
    std::string pilot;
    for (double dt : b.pilot_dt) pilot += (pilot.empty() ? "" : ", ") + g3(dt);
    return "Timestep budget (dt in s; none: no such limit): stability = the explicit drag limit "
           "interval·m/(2k·(v_max + |wind|)) at v_max = " + g3(b.max_speed) +
           " m/s (interval 2 for euler, symplectic, book, heun; 2.785 for rk4); tunnelling = discrete collisions "
           "miss at most " + g3(100.0 * b.miss) + " % of uniformly spread passes at v_max; accuracy = (tol/C)^(1/p) "
           "with err = C·dt^p fitted to the max position error of a pilot on this scene at dt = " + pilot +
           " s (unknown when the pilot shows no convergence, p < 0.5; \"at least\": every pilot error is within the "
           "tolerance, the largest pilot dt is a lower bound); budget = the smallest of the three. The "
           "accuracy column extrapolates a fit to a chaotic scene's error: the sweep below measures.";
}

}  // namespace

std::vector<std::string> budget_head(const TimestepBudget& b) { return head_of(b); }

std::vector<std::vector<std::string>> budget_rows(const TimestepBudget& b) {
    std::vector<std::vector<std::string>> rows;
    for (const BudgetLine& l : b.lines) rows.push_back(cells_of(l));
    return rows;
}

std::string budget_legend(const TimestepBudget& b) { return legend_of(b); }

std::string budget_text(const TimestepBudget& b) {
    std::vector<std::vector<std::string>> rows{head_of(b)};
    for (const BudgetLine& l : b.lines) rows.push_back(cells_of(l));
    std::vector<std::size_t> w(rows.front().size(), 0);
    for (const auto& r : rows)
        for (std::size_t k = 0; k < r.size(); ++k) w[k] = std::max(w[k], r[k].size());
    std::string t;
    for (const auto& r : rows) {
        for (std::size_t k = 0; k < r.size(); ++k) t += r[k] + std::string(k + 1 < r.size() ? w[k] - r[k].size() + 2 : 0, ' ');
        t += "\n";
    }
    return t + "\n" + legend_of(b) + "\n";
}

std::string budget_markdown(const TimestepBudget& b) {
    auto line = [](const std::vector<std::string>& c) {
        std::string l = "|";
        for (const std::string& x : c) l += " " + x + " |";
        return l + "\n";
    };
    const std::vector<std::string> h = head_of(b);
    std::string t = line(h) + line(std::vector<std::string>(h.size(), "---"));
    for (const BudgetLine& l : b.lines) t += line(cells_of(l));
    return t + "\n" + legend_of(b) + "\n";
}

std::string budget_csv(const TimestepBudget& b) {
    std::string t = "scalar,integrator,collisions,dt_stability,dt_tunnelling,order_p,constant_c,pilot_points";
    for (double tol : b.tolerances) t += ",dt_accuracy_" + tol_tag(tol);
    for (double tol : b.tolerances) t += ",dt_" + tol_tag(tol) + ",limit_" + tol_tag(tol);
    t += "\n";
    auto num = [](double v) {
        char s[40];
        std::snprintf(s, sizeof s, "%.17g", v);
        return std::string(s);
    };
    for (const BudgetLine& l : b.lines) {
        t += std::string(to_string(l.scalar)) + "," + to_string(l.integrator) + "," + to_string(l.collisions) + "," +
             num(l.stability) + "," + num(l.tunnelling) + "," + num(l.fit.p) + "," + num(l.fit.c) + "," +
             std::to_string(l.fit.points);
        for (double a : l.accuracy) t += "," + num(a);
        for (std::size_t i = 0; i < l.smallest.size(); ++i) t += "," + num(l.smallest[i]) + "," + l.limit[i];
        t += "\n";
    }
    return t;
}

}  // namespace eulerlab
