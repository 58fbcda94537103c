// Study 5: tuning (DESIGN.md §4). For each book preset, at the tolerances 1 m and 0.1 m,
// the cheapest configuration (integrator, dt, collisions, arithmetic) that stays stable,
// misses at most 1 % of uniformly spread obstacle passes and meets the tolerance against
// the reference, found by studies/tune.h, with its counted work (the decision) and its
// measured CPU (reported), and the table of every integrator.
//
// Float and double are tried for every integrator, and the book's own scheme also in the
// published program's arithmetic (listing): the presets compute as the book does, and the
// study shows what float costs in accuracy. One sweep per preset serves both tolerances
// (it runs down to the first confirmed pass of the tighter one).
//
// A diagnostic explains the float floor: a step that moves a coordinate by less than half
// its ulp (1.5e-5 m at x = 441 m) moves nothing, so in float a slow particle can stay put
// for good while the reference moves on. It counts particles whose float position stays
// bit-for-bit constant over a window of at least 1 s while their velocity is not zero and
// the reference moves them by more than 0.1 m; the same count in double is the control.
#include "studies/tuning.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "reference/reference.h"
#include "sim/plan.h"
#include "sim/run.h"
#include "sim/scene_toml.h"
#include "studies/study_files.h"
#include "studies/sweep.h"
#include "studies/tune.h"

namespace eulerlab {

namespace {

using study_files::num;

struct Preset {
    std::string name;  // file stem, e.g. "book-code"
    std::string tag;   // in figure names, e.g. "book_code"
};

const std::vector<Preset> presets{{"book-text", "book_text"}, {"book-code", "book_code"}};
const std::vector<double> tolerances{1.0, 0.1};  // m

std::string tol_tag(double t) { return t >= 1.0 ? "1m" : "0p1m"; }
std::string tol_text(double t) { return t >= 1.0 ? "1 m" : "0.1 m"; }

TuneOptions options_for(bool quick) {
    TuneOptions o;
    o.scalars = {ScalarKind::f32, ScalarKind::f64};
    o.book_scalars = {ScalarKind::listing};  // the book's own scheme in the published program's arithmetic
    if (quick) {
        // Fewer particles and candidates: the same 30 s, because the errors of these
        // scenes grow with every bounce and a shorter run would hide that.
        o.particles = 30;
        o.divisors = {1, 2, 4, 5, 10, 20, 40, 50, 100};
        o.repetitions = 2;
    } else {
        o.particles = 100;
        o.repetitions = 3;
    }
    return o;
}

// Loaded from the source tree, but named by its path in the project: report files carry
// no machine paths.
Scene load_preset(const Preset& p) {
    Scene s = load_scene_file(scenes_source_dir() + "/" + p.name + ".toml");
    s.source = "scenes/" + p.name + ".toml";
    return s;
}

struct PresetRun {
    Preset preset;
    std::vector<TuneResult> results;  // one per tolerance
};

// ------------------------------------------------------------------------------------
// Tables.

void write_candidates(const StudyContext& ctx, StudySummary& s, const PresetRun& run) {
    study_files::File f = study_files::open_table(ctx, s, "tuning-" + run.preset.name + ".csv");
    std::fputs("scalar,integrator,collisions,response,divisor,dt,stable,tunnel_safe,abandoned,max_error,rms_error,"
               "particle_steps,rhs_evals,contact_tests,cost_wu,cpu_measured_s,timed_runs\n", f.get());
    for (const TuneConfig& c : run.results.front().sweep.configs) {
        for (const TuneCandidate& k : c.candidates) {
            const double err = k.stable && !k.abandoned ? k.max_position_error : NAN;
            const double rms = k.stable && !k.abandoned ? k.rms_position_error : NAN;
            std::fprintf(f.get(), "%s,%s,%s,%s,%d,%s,%d,%d,%d,%s,%s,%s,%s,%s,%s,%s,%d\n", to_string(c.scalar),
                         to_string(c.integrator), to_string(c.collisions), to_string(c.response), k.divisor,
                         num(k.dt).c_str(), int(k.stable), int(k.tunnel_safe), int(k.abandoned), num(err).c_str(),
                         num(rms).c_str(), num(k.work.particle_steps).c_str(), num(k.work.rhs_evals).c_str(),
                         num(k.work.contact_tests).c_str(), num(k.cost).c_str(), num(k.cpu_measured).c_str(),
                         k.timed_runs);
        }
    }
}

const TuneCandidate* recommended(const TuneResult& r) {
    if (!r.recommended) return nullptr;
    const TuneRow& row = r.rows[*r.recommended];
    return &r.sweep.configs[row.config].candidates[*row.passing];
}

const TuneConfig* recommended_config(const TuneResult& r) {
    return r.recommended ? &r.sweep.configs[r.rows[*r.recommended].config] : nullptr;
}

void write_picks(const StudyContext& ctx, StudySummary& s, const PresetRun& run) {
    study_files::File f = study_files::open_table(ctx, s, "tuning-" + run.preset.name + "-picks.csv");
    std::fputs("tolerance,scalar,integrator,collisions,dt,max_error\n", f.get());
    for (const TuneResult& r : run.results) {
        const TuneCandidate* c = recommended(r);
        if (!c) continue;
        const TuneConfig* cfg = recommended_config(r);
        std::fprintf(f.get(), "%s,%s,%s,%s,%s,%s\n", num(r.tolerance).c_str(), to_string(cfg->scalar),
                     to_string(cfg->integrator), to_string(cfg->collisions), num(c->dt).c_str(),
                     num(c->max_position_error).c_str());
    }
}

void write_text_file(const StudyContext& ctx, StudySummary& s, const std::string& name, const std::string& text) {
    study_files::File f = study_files::open_table(ctx, s, name);
    std::fputs(text.c_str(), f.get());
}

// The timestep budget of the preset: all of it as CSV; its double lines in the report.
void write_budget(const StudyContext& ctx, StudySummary& s, const PresetRun& run) {
    const TimestepBudget& all = run.results.front().sweep.budget;
    write_text_file(ctx, s, "tuning-" + run.preset.name + "-budget.csv", budget_csv(all));
    TimestepBudget shown = all;
    shown.lines.clear();
    for (const BudgetLine& l : all.lines)
        if (l.scalar == ScalarKind::f64 || l.integrator == IntegratorKind::book) shown.lines.push_back(l);
    nlohmann::json t = {{"caption", "Timestep budget of " + run.preset.name + " (" +
                                        std::to_string(run.results.front().sweep.particles) +
                                        " particles; double, and the book's scheme in every arithmetic; all lines in "
                                        "tuning/tuning-" + run.preset.name + "-budget.csv):"},
                        {"head", budget_head(shown)},
                        {"rows", budget_rows(shown)},
                        {"note", budget_legend(shown)}};
    s.extra["tables"].push_back(std::move(t));
}

void write_page(const StudyContext& ctx, StudySummary& s, const PresetRun& run) {
    std::string md = "# Tuning: " + run.preset.name + (ctx.quick ? " (quick size)" : "") + "\n\n";
    md += "## Timestep budget\n\n" + budget_markdown(run.results.front().sweep.budget) + "\n";
    for (const TuneResult& r : run.results)
        md += tune_markdown(r, run.preset.name + " at a tolerance of " + tol_text(r.tolerance)) + "\n";
    md += "Plot: tuning-" + run.preset.name + ".png (error against dt per integrator).\n";
    write_text_file(ctx, s, "tuning-" + run.preset.name + ".md", md);
    nlohmann::json j;
    j["preset"] = run.preset.name;
    j["results"] = nlohmann::json::array();
    for (const TuneResult& r : run.results) j["results"].push_back(to_json(r));
    write_text_file(ctx, s, "tuning-" + run.preset.name + ".json", j.dump(2) + "\n");
}

void plot_preset(const StudyContext& ctx, StudySummary& s, const PresetRun& run) {
    const std::string dir = ctx.out_dir + "/";
    study_files::plot(ctx, s, "tuning.gp", "tuning-" + run.preset.name,
                      {{"data", gp_string(dir + "tuning-" + run.preset.name + ".csv")},
                       {"picks", gp_string(dir + "tuning-" + run.preset.name + "-picks.csv")},
                       {"title", gp_string("Tuning " + run.preset.name + ": max position error against dt (" +
                                           std::to_string(run.results.front().sweep.particles) + " particles, " +
                                           num(run.results.front().sweep.t_end) + " s)")},
                       {"tol1", num(tolerances[0])},
                       {"tol2", num(tolerances[1])}});
}

// ------------------------------------------------------------------------------------
// Numbers read from a sweep.

// Smallest max error of any candidate whose configuration matches.
template <class Pred>
double best_error(const TuneSweep& sw, Pred match) {
    double best = std::numeric_limits<double>::infinity();
    for (const TuneConfig& c : sw.configs)
        if (match(c))
            for (const TuneCandidate& k : c.candidates) best = std::min(best, k.max_position_error);
    return best;
}

const TuneConfig* config_of(const TuneSweep& sw, IntegratorKind k, CollisionMode m, ScalarKind x) {
    for (const TuneConfig& c : sw.configs)
        if (c.integrator == k && c.collisions == m && c.scalar == x) return &c;
    return nullptr;
}

// What a higher order buys: the geometric mean, over the dt both measured, of a number
// of rk4 over the same number of symplectic Euler (double, collisions `m`). For the rms
// error: below 1 rk4 is more accurate at the same dt; 1 or more, it buys nothing.
double rk4_over_symplectic(const TuneSweep& sw, double TuneCandidate::*field, CollisionMode m = CollisionMode::swept) {
    const TuneConfig* a = config_of(sw, IntegratorKind::rk4, m, ScalarKind::f64);
    const TuneConfig* b = config_of(sw, IntegratorKind::symplectic, m, ScalarKind::f64);
    if (!a || !b) return NAN;
    double sum = 0.0;
    int n = 0;
    for (std::size_t j = 0; j < std::min(a->candidates.size(), b->candidates.size()); ++j) {
        const TuneCandidate &ca = a->candidates[j], &cb = b->candidates[j];
        const double ea = ca.*field, eb = cb.*field;
        if (ca.abandoned || cb.abandoned || !(std::isfinite(ea) && std::isfinite(eb) && ea > 0.0 && eb > 0.0))
            continue;
        sum += std::log(ea / eb);
        ++n;
    }
    return n > 0 ? std::exp(sum / n) : NAN;
}

// The book's scheme as published (listing arithmetic, force response).
const TuneConfig* book_config(const TuneSweep& sw) {
    return config_of(sw, IntegratorKind::book, CollisionMode::discrete, ScalarKind::listing);
}

// ... at the scene's own dt: stable?
double book_stable_at_spacing(const TuneSweep& sw) {
    const TuneConfig* c = book_config(sw);
    return c && !c->candidates.empty() && c->candidates.front().divisor == 1 && c->candidates.front().stable ? 1.0 : 0.0;
}

double book_error_at_spacing(const TuneSweep& sw) {
    const TuneConfig* c = book_config(sw);
    return c && !c->candidates.empty() && c->candidates.front().divisor == 1 ? c->candidates.front().max_position_error
                                                                             : NAN;
}

// The dt of its smallest error on the ladder.
double book_best_dt(const TuneSweep& sw) {
    const TuneConfig* c = book_config(sw);
    if (!c || c->candidates.empty()) return NAN;
    const TuneCandidate* best = &c->candidates.front();
    for (const TuneCandidate& k : c->candidates)
        if (k.max_position_error < best->max_position_error) best = &k;
    return best->dt;
}

std::size_t meeting(const TuneResult& r) {
    std::size_t n = 0;
    for (const TuneRow& row : r.rows) n += row.passing.has_value();
    return n;
}

const TuneCandidate* book_pass(const TuneResult& r, ScalarKind x) {
    for (const TuneRow& row : r.rows) {
        const TuneConfig& c = r.sweep.configs[row.config];
        if (c.integrator == IntegratorKind::book && c.scalar == x && row.passing) return &c.candidates[*row.passing];
    }
    return nullptr;
}

// ------------------------------------------------------------------------------------
// The float diagnostic.

struct Stagnation {
    int particles = 0;        // stuck in float
    int control = 0;          // the same test in double
    double longest = 0.0;     // s: longest stuck window in float
    double dt = 0.0;          // s: the step used
};

template <class A>
void fields(A& a, Stagnation& s) { a(s.particles, s.control, s.longest, s.dt); }

// Longest run of samples (s) over which the simulated position is bit-for-bit constant,
// the simulated velocity is not zero and the reference moves by more than 0.1 m.
double stuck_window(const Trajectory& sim, const Trajectory& ref, std::size_t i) {
    double longest = 0.0;
    std::size_t start = 0;
    for (std::size_t k = 1; k <= sim.t.size(); ++k) {
        const bool same = k < sim.t.size() && sim.samples[k].x[i] == sim.samples[start].x[i] &&
                          sim.samples[k].y[i] == sim.samples[start].y[i] &&
                          (sim.samples[k].vx[i] != 0.0 || sim.samples[k].vy[i] != 0.0);
        if (same) continue;
        const std::size_t end = k - 1;
        const double moved = std::hypot(ref.samples[end].x[i] - ref.samples[start].x[i],
                                        ref.samples[end].y[i] - ref.samples[start].y[i]);
        if (moved > 0.1) longest = std::max(longest, sim.t[end] - sim.t[start]);
        start = k;
    }
    return longest;
}

template <class T>
Trajectory run_sampled(const Scene& scene, long long every) {
    Trajectory tr;
    RunOptions ro;
    ro.steps_per_sample = every;
    run_simulation<T>(compile_plan<T>(scene), ro, collect_into<T>(tr));
    return tr;
}

// book-code, its first 100 particles, symplectic with swept collisions at dt = 1 ms.
Stagnation count_stagnation() {
    const Scene preset = load_preset({"book-code", "book_code"});
    Scene s = with_first_particles(preset, 100);
    s.run.integrator = IntegratorKind::symplectic;
    s.run.collisions = CollisionMode::swept;
    s.run.response = ResponseMode::impulse;
    const long long every = 100;
    const double spacing = s.run.dt;
    s.run.dt = spacing / double(every);
    const Trajectory ref =
        integrate_reference(compile_plan<double>(s), uniform_sample_times(s.run.t_end, spacing), {}).trajectory;
    const Trajectory f = run_sampled<float>(s, every), d = run_sampled<double>(s, every);
    Stagnation st;
    st.dt = s.run.dt;
    for (std::size_t i = 0; i < ref.samples.front().size(); ++i) {
        const double wf = stuck_window(f, ref, i), wd = stuck_window(d, ref, i);
        st.longest = std::max(st.longest, wf);
        st.particles += wf >= 1.0;
        st.control += wd >= 1.0;
    }
    return st;
}

// ------------------------------------------------------------------------------------
// Figures, findings, explanation.

void add_result_figures(StudySummary& s, const PresetRun& run, const TuneResult& r) {
    const std::string sfx = run.preset.tag + "_" + tol_tag(r.tolerance);
    const std::string at = run.preset.name + " at " + tol_text(r.tolerance) + ": ";
    s.add("configs_meeting_" + sfx, double(meeting(r)), "1",
          at + "configurations (integrator x collisions x arithmetic, of " + std::to_string(r.rows.size()) +
              ") with a confirmed passing dt on the ladder");
    const TuneCandidate* c = recommended(r);
    if (!c) return;  // the recommendation's figures exist only when one passes
    s.add("recommended_dt_" + sfx, c->dt, "s", at + "dt of the cheapest passing configuration");
    s.add("recommended_cost_" + sfx, c->cost, "wu",
          at + "its counted work per particle per simulated second, priced by the cost model (README)");
    s.add("recommended_cpu_" + sfx + "_measured_s", c->cpu_measured, "s",
          at + "its measured CPU seconds per particle per simulated second (minimum of the timed runs; reported, "
          "not decided on)");
    s.add("recommended_error_ratio_" + sfx, c->max_position_error / r.tolerance, "1",
          at + "its max position error over the tolerance (<= 1 by the criterion)");
    s.add("recommended_cost_over_reference_" + sfx, c->cost / r.sweep.reference_cost, "1",
          at + "its counted work over the reference's (CVODE, rtol 1e-10) on the same particles, in the same units");
    if (const TuneCandidate* b = book_pass(r, ScalarKind::listing))
        s.add("speedup_vs_book_" + sfx, b->cost / c->cost, "1",
              at + "counted work of the book's scheme (listing) at its own passing dt over the recommendation's");
}

void add_preset_figures(StudySummary& s, const PresetRun& run) {
    const TuneSweep& sw = run.results.front().sweep;
    const std::string& p = run.preset.tag;
    s.add("reference_error_estimate_" + p, sw.reference_error, "m",
          run.preset.name + ": max position error of the reference against itself at rtol/100");
    s.add("reference_cost_" + p, sw.reference_cost, "wu",
          run.preset.name + ": the reference's counted work per particle per simulated second (cost model)");
    s.add("reference_cpu_" + p + "_measured_s", sw.reference_cpu_measured, "s",
          run.preset.name + ": the reference's measured CPU seconds per particle per simulated second (reported)");
    // Configurations of one arithmetic, optionally of one integrator and one collision mode.
    auto is = [](std::optional<IntegratorKind> k, std::optional<CollisionMode> m, ScalarKind x) {
        return [=](const TuneConfig& c) {
            return (!k || c.integrator == *k) && (!m || c.collisions == *m) && c.scalar == x;
        };
    };
    const std::optional<IntegratorKind> any;
    s.add("best_error_float_" + p, best_error(sw, is(any, std::nullopt, ScalarKind::f32)), "m",
          run.preset.name + ": smallest max position error of any float configuration and dt tried");
    s.add("best_error_double_" + p, best_error(sw, is(any, std::nullopt, ScalarKind::f64)), "m",
          run.preset.name + ": smallest max position error of any double configuration and dt tried");
    s.add("best_error_discrete_double_" + p, best_error(sw, is(any, CollisionMode::discrete, ScalarKind::f64)), "m",
          run.preset.name + ": the same over discrete collisions in double");
    s.add("best_error_swept_double_" + p, best_error(sw, is(any, CollisionMode::swept, ScalarKind::f64)), "m",
          run.preset.name + ": the same over swept collisions in double");
    s.add("book_best_error_" + p, best_error(sw, is(IntegratorKind::book, std::nullopt, ScalarKind::listing)), "m",
          run.preset.name + ": smallest max position error of the book's own scheme (listing arithmetic, force "
          "response) at any dt of the ladder");
    s.add("book_best_dt_" + p, book_best_dt(sw), "s",
          run.preset.name + ": the dt at which the book's own scheme (listing) has that smallest error");
    s.add("book_error_at_spacing_" + p, book_error_at_spacing(sw), "m",
          run.preset.name + ": max position error of the book's own scheme (listing) at the scene's dt, 0.1 s");
    s.add("rk4_over_symplectic_cost_" + p, rk4_over_symplectic(sw, &TuneCandidate::cost), "1",
          run.preset.name + ": the same mean of counted work(rk4) / work(symplectic) (cost model)");
    s.add("rk4_over_symplectic_rms_" + p, rk4_over_symplectic(sw, &TuneCandidate::rms_position_error), "1",
          run.preset.name + ": geometric mean over the dt both tried of rms error(rk4) / rms error(symplectic), "
          "swept collisions, double (below 1: rk4 more accurate at the same dt)");
    s.add("rk4_over_symplectic_rms_split_" + p,
          rk4_over_symplectic(sw, &TuneCandidate::rms_position_error, CollisionMode::split), "1",
          run.preset.name + ": the same ratio with split collisions (the step cut at the contact on each "
          "integrator's own path), double");
    s.add("best_error_split_double_" + p, best_error(sw, is(any, CollisionMode::split, ScalarKind::f64)), "m",
          run.preset.name + ": the smallest max position error over split collisions in double");
    s.add("book_stable_at_spacing_" + p, book_stable_at_spacing(sw), "1",
          run.preset.name + ": 1 when the book's scheme (float, force response) stays stable at the scene's dt");
    for (const TuneResult& r : run.results) add_result_figures(s, run, r);
}

std::string g3(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return b;
}

std::string pick_text(const TuneResult& r) {
    const TuneCandidate* c = recommended(r);
    if (!c) return "nothing meets " + tol_text(r.tolerance);
    const TuneConfig* cfg = recommended_config(r);
    const std::string unconfirmed = r.sweep.confirm && c->smallest ? ", the smallest dt tried: unconfirmed" : "";
    return cfg->label() + " at dt = " + g3(c->dt) + " s (error " + g3(c->max_position_error) + " m, work " +
           g3(c->cost) + " wu per particle-second, " + g3(c->cost / r.sweep.reference_cost) +
           "x the reference's" + unconfirmed + ")";
}

std::vector<std::string> findings_of(const StudySummary& s, const std::vector<PresetRun>& runs, const Stagnation& st) {
    std::vector<std::string> f;
    auto fig = [&](const std::string& n) { const Figure* x = s.find(n); return x ? x->value : NAN; };
    for (const PresetRun& run : runs) {
        const TuneResult& r1 = run.results.front();
        f.push_back(run.preset.name + ", " + std::to_string(r1.sweep.particles) + " particles over " +
                    g3(r1.sweep.t_end) + " s: at 1 m the cheapest passing setting is " + pick_text(r1) +
                    "; at 0.1 m " + pick_text(run.results.back()) + ". The book's own scheme (listing arithmetic, "
                    "one-step impact force) has its smallest error on the ladder, " +
                    g3(fig("book_best_error_" + run.preset.tag)) + " m, at dt = " +
                    g3(fig("book_best_dt_" + run.preset.tag)) + " s; at the preset's dt of 0.1 s its error is " +
                    g3(fig("book_error_at_spacing_" + run.preset.tag)) + " m.");
    }
    const bool float_worse = fig("best_error_float_book_code") > fig("best_error_double_book_code") &&
                             fig("best_error_float_book_text") > fig("best_error_double_book_text");
    f.push_back(std::string(float_worse ? "Float costs accuracy" : "Float and double compare") +
                ": the smallest error of any float setting is " +
                g3(fig("best_error_float_book_code")) + " m on book-code and " + g3(fig("best_error_float_book_text")) +
                " m on book-text, against " + g3(fig("best_error_double_book_code")) + " m and " +
                g3(fig("best_error_double_book_text")) + " m in double. At dt = " + g3(st.dt) + " s, " +
                std::to_string(st.particles) + " of the first 100 book-code particles sit bit-for-bit still in float "
                "for a second or more (longest " + g3(st.longest) + " s) while moving and while the reference moves "
                "them: a step below half an ulp moves nothing (double: " + std::to_string(st.control) + ").");
    f.push_back("The book code's collision tolerance (contact at s <= 1 m, then moved in to touching) is part of "
                "its contact law; the reference and the discrete, swept and split tests all solve it. On book-code "
                "discrete settings in double reach " + g3(fig("best_error_discrete_double_book_code")) +
                " m at best, swept ones " + g3(fig("best_error_swept_double_book_code")) + " m and split ones " +
                g3(fig("best_error_split_double_book_code")) + " m; on book-text (tolerance 0) discrete settings reach " +
                g3(fig("best_error_discrete_double_book_text")) + " m.");
    return f;
}

// The counted work of the book's scheme as published at the scene's dt (wu per particle-second).
double book_cost_at_spacing(const TuneSweep& sw) {
    const TuneConfig* c = book_config(sw);
    return c && !c->candidates.empty() ? c->candidates.front().cost : NAN;
}

std::string cost_sentence(const StudySummary& s, const PresetRun& run) {
    const Figure* ratio = s.find("recommended_cost_over_reference_" + run.preset.tag + "_1m");
    if (!ratio) return "";
    const std::string at =
        "on " + run.preset.name + " the 1 m setting takes " + g3(ratio->value) + "x the reference's counted work";
    return ratio->value > 1.0 ? at + ", so there an event-located solver is the cheaper way to that accuracy"
                              : at + ", still cheaper than the event-located solver";
}

// One sentence on the budget of a preset: the two closed-form limits of symplectic Euler
// with discrete collisions and the budget of a swept and a split line at 1 cm.
std::string budget_sentence(const PresetRun& run) {
    const TimestepBudget& b = run.results.front().sweep.budget;
    auto find = [&](IntegratorKind k, CollisionMode m) -> const BudgetLine* {
        for (const BudgetLine& l : b.lines)
            if (l.integrator == k && l.collisions == m && l.scalar == ScalarKind::f64) return &l;
        return nullptr;
    };
    const BudgetLine* d = find(IntegratorKind::symplectic, CollisionMode::discrete);
    const BudgetLine* w = find(IntegratorKind::symplectic, CollisionMode::swept);
    const BudgetLine* r = find(IntegratorKind::rk4, CollisionMode::split);
    if (!d || !w || !r || b.tolerances.size() < 2) return "";
    auto dt = [](const BudgetLine& l, std::size_t i) {
        return std::isnan(l.smallest[i]) ? std::string("unknown") : g3(l.smallest[i]) + " s (" + l.limit[i] + ")";
    };
    return "On " + run.preset.name + " the explicit drag limit at v_max = " + g3(b.max_speed) + " m/s is " +
           g3(d->stability) + " s and discrete collisions need dt <= " + g3(d->tunnelling) +
           " s to miss at most 1 % of passes, so accuracy sets the step: at 1 cm the budget is " + dt(*w, 1) +
           " for symplectic/swept and " + dt(*r, 1) + " for rk4/split (pilot fits p = " + g3(w->fit.p) + " and " +
           g3(r->fit.p) + "). ";
}

std::string explanation_of(const StudySummary& s, const std::vector<PresetRun>& runs, const Stagnation& st) {
    auto fig = [&](const std::string& n) { const Figure* x = s.find(n); return x ? x->value : NAN; };
    const PresetRun& text = runs.front();
    const PresetRun& code = runs.back();
    std::string e =
        "Tuning asks which integrator, step and collision test keep every particle within a tolerance of where it "
        "should be, and what that costs. Every configuration ran at dt = 0.1 s / k and was compared, every 0.1 s, "
        "with a reference that applies each bounce as an exact impulse at the exact contact time. ";
    e += "On book-code the cheapest way to 1 m is " + pick_text(code.results.front()) + "; on book-text it is " +
         pick_text(text.results.front()) + ". ";
    e += "The timestep budget (table) gives each configuration's largest dt from stability, tunnelling and "
         "accuracy before any sweep. " + budget_sentence(code) + budget_sentence(text);
    e += "Bounces off round obstacles magnify small differences, so over 30 s the error falls only slowly with dt "
         "(the plots), and what limits accuracy is the contact handling, not the integrator's order: with swept "
         "collisions in double, rk4's rms error at the same dt is on average " +
         g3(fig("rk4_over_symplectic_rms_book_code")) + "x symplectic Euler's on book-code and " +
         g3(fig("rk4_over_symplectic_rms_book_text")) + "x on book-text (below 1 would be a gain), at " + g3(fig("rk4_over_symplectic_cost_book_code")) +
         "x the work (book-code). With split collisions, which keep each integrator's order through a bounce, the "
         "same ratio is " + g3(fig("rk4_over_symplectic_rms_split_book_code")) + "x on book-code and " +
         g3(fig("rk4_over_symplectic_rms_split_book_text")) + "x on book-text (best split error in double " +
         g3(fig("best_error_split_double_book_code")) + " m and " + g3(fig("best_error_split_double_book_text")) +
         " m). ";
    e += "Three choices matter more: swept or split collisions (the contact time instead of an overlap test at "
         "the step's start); double precision (in float a unit in the last place is " +
         g3(std::nextafter(512.0f, 1024.0f) - 512.0f) + " m at x = 512 m, and a step that would move a particle by "
         "less than half of it moves nothing: " + std::to_string(st.particles) +
         " of the first 100 book-code particles freeze for a second or more, the best float error there is " +
         g3(fig("best_error_float_book_code")) + " m); and, for book-code, its 1 m collision tolerance, part of the contact law that the reference and "
         "every collision test solve (contact on the shell, then moved in to touching), which sets a floor of its "
         "own: the best error in double is " + g3(fig("best_error_swept_double_book_code")) + " m swept, " +
         g3(fig("best_error_split_double_book_code")) + " m split and " +
         g3(fig("best_error_discrete_double_book_code")) + " m discrete, at any dt. ";
    e += "Accuracy costs work (counted, priced by the fixed cost model of the README; the CPU seconds measured "
         "beside it are in the tables and decide nothing): the reference takes " +
         g3(fig("reference_cost_book_code")) + " wu per particle-second on book-code and " +
         g3(fig("reference_cost_book_text")) + " wu on book-text; " +
         cost_sentence(s, code) + (s.find("recommended_cost_over_reference_book_text_1m") ? "; " : "") +
         cost_sentence(s, text) + ". ";
    e += "What to choose: for plausible motion the book's own scheme (listing arithmetic) at dt = 0.1 s is " +
         std::string(fig("book_stable_at_spacing_book_code") > 0 && fig("book_stable_at_spacing_book_text") > 0
                         ? "stable"
                         : "not even stable") +
         " and the cheapest setting (" + g3(book_cost_at_spacing(code.results.front().sweep)) +
         " wu per particle-second on book-code), but no dt makes it accurate (best " +
         g3(fig("book_best_error_book_code")) + " m and " + g3(fig("book_best_error_book_text")) +
         " m). When trajectories must be right to a metre, use the recommended setting of the table (swept or split "
         "collisions, in double).";
    return e;
}

}  // namespace

StudySummary run_tuning_study(const StudyContext& ctx) {
    StudySummary s;
    TuneOptions opt = options_for(ctx.quick);
    opt.sweep = ctx.sweep;
    std::vector<Scene> scenes;
    for (const Preset& p : presets) scenes.push_back(load_preset(p));
    const std::vector<TuneSweep> sweeps = sweep_scenes(scenes, tolerances, opt);
    const Stagnation st = ctx.sweep->map<Stagnation>(1, [](std::size_t) { return count_stagnation(); })[0];
    if (ctx.sweep->partial()) return s;
    std::vector<PresetRun> runs;
    for (std::size_t i = 0; i < presets.size(); ++i) {
        const TuneSweep& sweep = sweeps[i];
        PresetRun run{presets[i], {}};
        for (double t : tolerances) run.results.push_back(evaluate_sweep(sweep, t));
        write_candidates(ctx, s, run);
        write_picks(ctx, s, run);
        write_page(ctx, s, run);
        write_budget(ctx, s, run);
        plot_preset(ctx, s, run);
        add_preset_figures(s, run);
        runs.push_back(std::move(run));
    }
    s.add("float_stuck_particles_book_code", double(st.particles), "1",
          "book-code, first 100 particles, symplectic + swept at dt = 1 ms in float: particles whose position stays "
          "bit-for-bit constant for >= 1 s while their velocity is not zero and the reference moves them > 0.1 m");
    s.add("double_stuck_particles_book_code", double(st.control), "1", "the same count in double (control)");
    s.add("float_stuck_longest_book_code", st.longest, "s", "the longest such window in float");
    s.findings = findings_of(s, runs, st);
    s.explanation = explanation_of(s, runs, st);
    s.extra["criteria"] = criterion_text(runs.front().results.front().sweep);
    s.extra["particles"] = opt.particles;
    s.extra["divisors"] = opt.divisors;
    s.extra["tolerances_m"] = tolerances;
    for (const PresetRun& run : runs) s.extra["summary_" + run.preset.tag] = {run.results[0].summary, run.results[1].summary};
    return s;
}

}  // namespace eulerlab
