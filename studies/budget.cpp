#include "studies/budget.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "reference/compare.h"
#include "sim/csv.h"
#include "sim/run.h"
#include "studies/comparison.h"
#include "studies/quantile.h"

namespace eulerlab {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kFineFactor = 100;  // the fine-dt row: dt / 100 (the book's 0.1 s -> 1 ms)

double removed(double row, double base) { return base > 0.0 ? 1.0 - row / base : kNaN; }

struct Variant {
    const char* name;
    std::string change;
    Scene scene;
    long long every;
};

std::vector<Variant> variants(const Scene& scene, long long every) {
    std::vector<Variant> v;
    auto with = [&](const char* name, std::string change, auto edit, long long ev) {
        Scene s = scene;
        edit(s.run);
        v.push_back({name, std::move(change), std::move(s), ev});
    };
    const long long same = every;
    with("impulse", "impact as one-step force -> impulse", [](RunDef& r) { r.response = ResponseMode::impulse; }, same);
    with("keep_loads", "loads on contact steps dropped -> kept",
         [](RunDef& r) { r.contact_loads = ContactLoads::keep; }, same);
    with("double", std::string(to_string(scene.run.scalar)) + " arithmetic -> double",
         [](RunDef& r) { r.scalar = ScalarKind::f64; }, same);
    with("swept", "discrete contacts -> exact-time (swept, impulse)", [](RunDef& r) {
        r.collisions = CollisionMode::swept;
        r.response = ResponseMode::impulse;
    }, same);
    const double fine = scene.run.dt / kFineFactor;
    with("fine_dt", "dt " + format_number(scene.run.dt) + " -> " + format_number(fine) + " s",
         [fine](RunDef& r) { r.dt = fine; }, every * kFineFactor);
    return v;
}

BudgetRow measure(const char* name, const std::string& change, const Trajectory& run, const Trajectory& reference,
                  const WorldDef& world, double threshold) {
    BudgetRow row;
    row.name = name;
    row.change = change;
    const ParticleErrors pe = particle_errors(run, reference, world, threshold);
    if (pe.max_error.empty()) return row;
    row.max_error = *std::max_element(pe.max_error.begin(), pe.max_error.end());
    row.median_error = quantile(pe.max_error, 0.5);
    row.p90_error = quantile(pe.max_error, 0.9);
    const Horizon h = horizon_of(pe, run.t.back(), threshold);
    row.horizon_median = h.median;
    row.horizon_p10 = h.p10;
    row.horizon_p90 = h.p90;
    row.never_exceeded = h.never_exceeded;
    return row;
}

BudgetRow unstable_row(const char* name, const std::string& change, const Instability& in) {
    BudgetRow row;
    row.name = name;
    row.change = change;
    row.unstable = true;
    row.instability = "particle " + std::to_string(in.id) + " at t = " + format_number(in.t) + " s: " + in.cause;
    row.max_error = row.median_error = row.p90_error = row.horizon_median = kNaN;
    row.horizon_p10 = row.horizon_p90 = kNaN;
    row.removed_median = row.removed_p90 = row.removed_max = kNaN;
    return row;
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// An error the reference resolves (at least 10x its own error estimate), else NaN.
double resolved(double err, const ErrorBudget& b) { return err >= 10.0 * b.reference_error ? err : kNaN; }

}  // namespace

ErrorBudget error_budget(const Scene& scene, long long every, const Trajectory& reference, const Trajectory* baseline,
                         const BudgetOptions& opt) {
    const double threshold = opt.threshold;
    ErrorBudget b;
    b.threshold = threshold;
    b.reference_error = opt.reference_error;
    b.t_end = scene.run.t_end;
    b.particles = reference.samples.empty() ? 0 : reference.samples[0].size();
    Trajectory own;
    if (!baseline) {
        const RunOutcome r = simulate_scene(scene, every, own);
        if (r.instability) throw std::runtime_error("budget: the scene itself went unstable");
        baseline = &own;
    }
    b.rows.push_back(measure("baseline", "the scene as given", *baseline, reference, scene.world, threshold));
    const BudgetRow base = b.rows.front();  // a copy: push_back below reallocates
    for (const Variant& v : variants(scene, every)) {
        Trajectory tr;
        const RunOutcome r = simulate_scene(v.scene, v.every, tr);
        if (r.instability) {
            b.rows.push_back(unstable_row(v.name, v.change, *r.instability));
            continue;
        }
        BudgetRow row = measure(v.name, v.change, tr, reference, scene.world, threshold);
        row.removed_median = removed(row.median_error, base.median_error);
        row.removed_p90 = removed(row.p90_error, base.p90_error);
        row.removed_max = removed(row.max_error, base.max_error);
        b.rows.push_back(row);
    }
    return b;
}

Horizon row_horizon(const ErrorBudget& b, const BudgetRow& r) {
    Horizon h;
    h.threshold = b.threshold;
    h.t_end = b.t_end;
    h.p10 = r.horizon_p10;
    h.median = r.horizon_median;
    h.p90 = r.horizon_p90;
    h.never_exceeded = r.never_exceeded;
    h.particles = b.particles;
    return h;
}

void print_budget(std::FILE* f, const ErrorBudget& b) {
    std::fprintf(f,
                 "error budget over %zu particles, %g s: each row switches one choice of the scene, against the same "
                 "reference\n  (errors: each particle's largest position error, m, resolved above 10x the reference's "
                 "estimate %.3g m; horizon: time to exceed %g m over particles, 10th percentile, median, 90th, s; "
                 "removed: share of the baseline's error)\n",
                 b.particles, b.t_end, b.reference_error, b.threshold);
    std::fprintf(f, "  %-11s %-50s %10s %10s %10s %20s %9s %9s\n", "row", "change", "max", "median", "p90",
                 "horizon 10/50/90 %", "removed", "(max)");
    for (const BudgetRow& r : b.rows) {
        if (r.unstable) {
            std::fprintf(f, "  %-11s %-50s unstable: %s\n", r.name.c_str(), r.change.c_str(), r.instability.c_str());
            continue;
        }
        const Horizon h = row_horizon(b, r);
        const std::string horizon = horizon_text(h, 0.1) + " " + horizon_text(h, 0.5) + " " + horizon_text(h, 0.9);
        char share[32] = "", share_max[32] = "";
        if (r.name != "baseline") {
            // +0.0: a share that rounds to zero prints as 0%, not -0%.
            std::snprintf(share, sizeof share, "%.0f%%", std::round(100.0 * r.removed_median) + 0.0);
            std::snprintf(share_max, sizeof share_max, "%.0f%%", std::round(100.0 * r.removed_max) + 0.0);
        }
        auto err = [&](double v) {
            char s[32];
            if (std::isfinite(resolved(v, b))) std::snprintf(s, sizeof s, "%.4g", v);
            else std::snprintf(s, sizeof s, "unresolved");
            return std::string(s);
        };
        std::fprintf(f, "  %-11s %-50s %10s %10s %10s %20s %9s %9s\n", r.name.c_str(), r.change.c_str(),
                     err(r.max_error).c_str(), err(r.median_error).c_str(), err(r.p90_error).c_str(),
                     horizon.c_str(), share, share_max);
    }
}

void write_budget_csv(std::FILE* f, const ErrorBudget& b) {
    std::fputs("name,change,max_error,median_error,p90_error,horizon_median,horizon_p10,horizon_p90,never_exceeded,"
               "removed_median,removed_p90,removed_max\n",
               f);
    auto num = [](double v) { return std::isfinite(v) ? format_number(v) : std::string(); };
    for (const BudgetRow& r : b.rows) {
        std::fprintf(f, "%s,\"%s\",%s,%s,%s,%s,%s,%s,%zu,%s,%s,%s\n", r.name.c_str(), r.change.c_str(),
                     num(resolved(r.max_error, b)).c_str(), num(resolved(r.median_error, b)).c_str(),
                     num(resolved(r.p90_error, b)).c_str(), num(r.horizon_median).c_str(),
                     num(r.horizon_p10).c_str(), num(r.horizon_p90).c_str(), r.never_exceeded, num(r.removed_median).c_str(),
                     num(r.removed_p90).c_str(), num(r.removed_max).c_str());
    }
}

nlohmann::json budget_json(const ErrorBudget& b) {
    nlohmann::json rows = nlohmann::json::array();
    for (const BudgetRow& r : b.rows) {
        nlohmann::json j{{"name", r.name},
                         {"change", r.change},
                         {"max_error", number_or_null(resolved(r.max_error, b))},
                         {"median_error", number_or_null(resolved(r.median_error, b))},
                         {"p90_error", number_or_null(resolved(r.p90_error, b))},
                         {"horizon_median", number_or_null(r.horizon_median)},
                         {"horizon_p10", number_or_null(r.horizon_p10)},
                         {"horizon_p90", number_or_null(r.horizon_p90)},
                         {"never_exceeded", r.never_exceeded},
                         {"removed_median", number_or_null(r.removed_median)},
                         {"removed_p90", number_or_null(r.removed_p90)},
                         {"removed_max", number_or_null(r.removed_max)}};
        if (r.unstable) j["instability"] = r.instability;
        rows.push_back(j);
    }
    return rows;
}

}  // namespace eulerlab
