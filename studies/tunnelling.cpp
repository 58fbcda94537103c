// Study 3: tunnelling through an obstacle (DESIGN.md §4).
//
// Setup, chosen so that the geometric prediction is exact: one obstacle of infinite mass
// (the book's radius R = 20 m), particles of radius r = 0.1 m fired along +x on straight
// lines y = cy + b (no gravity, no drag, no wind), integrator symplectic, response
// impulse, dt = 0.1 s. The speed sets the step ratio v·dt/(2R). Particle i starts at
// x = cx - Rt - phase_i·L (Rt = R + r + tol, L = v·dt), outside the widened disc, so its
// start-of-step samples hit the chord at a uniformly random offset.
//
// A particle "tunnels" when its line meets the disc (b < R + r) and it leaves past the
// obstacle with its velocity bit-for-bit unchanged: no response ever acted on it. The
// obstacle events (vn_in < 0) give the same classification; any disagreement is counted.
//
// The prediction (derived in studies/study_geometry.h): P(tunnel) = 1 - min(1, h/L) with
// h = sqrt(Rt² - b²) the HALF chord, because the discrete test only accepts samples
// that approach (x < cx), i.e. the first half of the chord.
//
// Phases are stratified for a fixed b: phase_k = (k + u_k)/N with u_k uniform from the
// study's seeded generator. Each phase is still uniform on [0, 1), but the count of
// phases in any arc of the unit circle then differs from N·(arc length) by less than 2,
// so a fixed-b measurement must lie within 2/N of the prediction: a test that can fail.
// The beam runs (b uniform over the disc) draw b and phase independently; their error
// is binomial and is reported in standard errors as well.
#include "studies/tunnelling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "sim/plan.h"
#include "sim/rng.h"
#include "sim/run.h"
#include "sim/scene_toml.h"
#include "sim/step.h"
#include "sim/world.h"
#include "studies/progress.h"
#include "studies/study_files.h"
#include "studies/study_geometry.h"
#include "studies/sweep.h"

namespace eulerlab {

namespace {

using study_files::num;

constexpr double R = 20.0;       // m, the book's obstacle radius
constexpr double r = 0.1;        // m, the book's particle radius
constexpr double dt = 0.1;       // s, the book's step
constexpr double reach = R + r;  // m: centre distance at touching
constexpr double cx = 512.0, cy = 400.0;
constexpr double book_tolerance = 1.0;  // m, the book code's collision tolerance

struct Sizes {
    int particles;        // per fixed-b point (stratified phases)
    int beam_particles;   // per beam point (independent b and phase)
    int ratios;           // log-spaced points of 0.05..20
    int impacts;          // points of b in [0, R + r)
    int onset_particles;  // stratified phases of the onset search
};

Sizes sizes_for(bool quick) {
    if (quick) return {1000, 2000, 13, 11, 1000};
    return {10000, 20000, 41, 41, 10000};
}

// The particles of one run: impact parameter and phase of each.
struct Beam {
    std::vector<double> b;       // m
    std::vector<double> phase;   // in [0, 1)
};

Beam fixed_b_beam(double b, int n, Rng& rng) {
    Beam beam;
    for (int k = 0; k < n; ++k) {
        beam.b.push_back(b);
        beam.phase.push_back((double(k) + rng.uniform_real(0.0, 1.0)) / double(n));
    }
    return beam;
}

Beam uniform_b_beam(int n, Rng& rng) {
    Beam beam;
    for (int k = 0; k < n; ++k) {
        beam.b.push_back(rng.uniform_real(0.0, reach));
        beam.phase.push_back(rng.uniform_real(0.0, 1.0));
    }
    return beam;
}

struct TunnelCount {
    long long hits = 0;         // particles whose line meets the disc (b < R + r)
    long long tunnelled = 0;    // of those, passed with the velocity unchanged
    long long mismatches = 0;   // velocity-based and event-based classifications disagree
    double fraction() const { return hits > 0 ? double(tunnelled) / double(hits) : 0.0; }
};

Scene tunnel_scene(CollisionMode mode, double tol, double speed, const Beam& beam) {
    Scene s = bare_scene("tunnelling study");
    s.run.integrator = IntegratorKind::symplectic;
    s.run.response = ResponseMode::impulse;
    s.run.collisions = mode;
    s.run.dt = dt;
    const double L = speed * dt, Rt = reach + tol;
    for (std::size_t i = 0; i < beam.b.size(); ++i) {
        add_particle(s, {cx - Rt - beam.phase[i] * L, cy + beam.b[i]}, {speed, 0.0}, 1.0, r);
    }
    ObstacleDef o;
    o.center = {cx, cy};
    o.radius = R;
    o.mass = std::numeric_limits<double>::infinity();
    o.restitution = 0.6;
    o.overlap_tolerance = tol;
    s.obstacle.push_back(o);
    return s;
}

// Runs one beam past the obstacle at step ratio v·dt/(2R) and classifies every particle.
TunnelCount count_tunnels(CollisionMode mode, double tol, double ratio, const Beam& beam) {
    const double L = ratio * 2.0 * R, speed = L / dt, Rt = reach + tol;
    // From at most Rt + L before the centre to beyond Rt after it, plus one spare step.
    const long long steps = static_cast<long long>(std::ceil((2.0 * Rt + L) / L)) + 1;
    Scene scene = tunnel_scene(mode, tol, speed, beam);
    scene.run.t_end = double(steps) * dt;
    const Plan<double> plan = compile_plan<double>(scene);
    World<double> w = make_world(plan, true);
    for (long long k = 0; k < steps; ++k) step(w);

    std::vector<unsigned char> responded(beam.b.size(), 0);
    for (const ImpactEvent& ev : w.events)
        if (ev.kind == EventKind::obstacle && ev.vn_in < 0.0) responded[ev.id] = 1;
    TunnelCount c;
    for (std::size_t i = 0; i < beam.b.size(); ++i) {
        if (!(beam.b[i] < reach)) continue;
        ++c.hits;
        const bool untouched = w.state.vx[i] == speed && w.state.vy[i] == 0.0;
        if (untouched && !(w.state.x[i] > cx + Rt))
            throw std::logic_error("tunnelling study: particle did not get past the obstacle");
        if (untouched) ++c.tunnelled;
        if (untouched == bool(responded[i])) ++c.mismatches;
    }
    return c;
}

std::vector<double> log_spaced(double lo, double hi, int n) {
    std::vector<double> v;
    for (int k = 0; k < n; ++k) v.push_back(lo * std::pow(hi / lo, double(k) / double(n - 1)));
    return v;
}

// One measured point of a sweep.
struct Row {
    CollisionMode mode;
    double tol;
    bool beam;       // b uniform over the disc (else the fixed b below)
    double ratio;
    double b;        // m (fixed-b rows)
    TunnelCount count;
    double predicted;
};

double predicted_fraction(const Row& row) {
    if (row.mode == CollisionMode::swept) return 0.0;
    const double L = row.ratio * 2.0 * R;
    if (row.beam) return geometry::beam_tunnel_fraction(reach, reach + row.tol, L);
    return geometry::discrete_tunnel_probability(row.b, reach, reach + row.tol, L);
}

// Binomial standard error of the prediction for the row's number of hits.
double standard_error(const Row& row) {
    const double p = row.predicted;
    return row.count.hits > 0 ? std::sqrt(p * (1.0 - p) / double(row.count.hits)) : 0.0;
}

Row measure(CollisionMode mode, double tol, bool beam, double ratio, double b, int n, Rng& rng) {
    Row row{mode, tol, beam, ratio, b, {}, 0.0};
    const Beam particles = beam ? uniform_b_beam(n, rng) : fixed_b_beam(b, n, rng);
    row.count = count_tunnels(mode, tol, ratio, particles);
    row.predicted = predicted_fraction(row);
    return row;
}

void write_rows(std::FILE* f, const std::vector<Row>& rows) {
    std::fputs("collisions,tolerance,kind,ratio,b,b_over_reach,particles,tunnelled,fraction,predicted,"
               "abs_error,standard_error\n", f);
    for (const Row& w : rows) {
        std::fprintf(f, "%s,%s,%s,%s,%s,%s,%lld,%lld,%s,%s,%s,%s\n", to_string(w.mode), num(w.tol).c_str(),
                     w.beam ? "beam" : "fixed_b", num(w.ratio).c_str(), num(w.beam ? NAN : w.b).c_str(),
                     num(w.beam ? NAN : w.b / reach).c_str(), w.count.hits, w.count.tunnelled,
                     num(w.count.fraction()).c_str(), num(w.predicted).c_str(),
                     num(std::fabs(w.count.fraction() - w.predicted)).c_str(), num(standard_error(w)).c_str());
    }
}

// Smallest step ratio at which a head-on particle tunnels, by geometric bisection on
// 0.05..20. With the start offsets used here a particle of phase u tunnels exactly when
// u <= 1 - Rt/L, which grows with L, so the search is monotone; the smallest stratified
// phase is below 1/N, so the measured onset lies within a factor 1/(1 - 1/N) above
// the prediction.
double measured_onset(double tol, int n, Rng& rng) {
    const Beam beam = fixed_b_beam(0.0, n, rng);
    auto tunnels = [&](double ratio) { return count_tunnels(CollisionMode::discrete, tol, ratio, beam).tunnelled > 0; };
    double lo = 0.05, hi = 20.0;
    if (tunnels(lo) || !tunnels(hi)) throw std::logic_error("tunnelling study: onset not bracketed by 0.05..20");
    for (int it = 0; it < 45; ++it) {
        const double mid = std::sqrt(lo * hi);
        (tunnels(mid) ? hi : lo) = mid;
    }
    return hi;
}

// The book's text preset as shipped (float, integrator book, force response, 30 s).
// At the end of a step a particle may overlap an obstacle or the ground by up to one
// step of travel: the next step's test resolves that, so it is penetration, not
// tunnelling. What the test never resolves is an overlap while the particle moves AWAY
// (v·n >= 0, n from the obstacle centre, or +y for the ground). Such a particle is
//   * passing through the rim (the second half of a chord) when it had no contact in
//     that step and did not overlap that obstacle at the step's start: a tunnel in flight;
//   * wedged when it had one: the snap out of one surface left it inside another
//     (the overlapping obstacles and the ground of the preset).
// Depth threshold 1 mm, far above the float rounding of a particle snapped to touching.
struct PresetCount {
    long long end_inside_obstacle = 0, end_below_ground = 0;   // centre inside R / below G at t_end
    long long rim_tunnels = 0, wedged = 0, in_ground = 0;      // distinct particles, any step
    double max_penetration = 0.0;   // m: deepest overlap of particle and obstacle at any step end
};

PresetCount count_book_text_escapes() {
    constexpr double depth = 1e-3;  // m
    const Scene scene = load_scene_file(scenes_source_dir() + "/book-text.toml");
    const Plan<float> plan = compile_plan<float>(scene);
    const double ground = scene.ground ? scene.ground->y : -std::numeric_limits<double>::infinity();
    const std::size_t n = plan.particle_count();
    const long long steps = step_count(scene.run.t_end, scene.run.dt).value_or(0);
    std::vector<unsigned char> tunnel(n, 0), wedge(n, 0), under(n, 0), contact(n, 0);
    PresetCount pc;
    World<float> w = make_world(plan, true);
    for (long long k = 0; k < steps; ++k) {
        const std::size_t first_event = w.events.size();
        const std::vector<float> x0 = w.state.x, y0 = w.state.y;
        step(w);
        std::fill(contact.begin(), contact.end(), 0);
        for (std::size_t e = first_event; e < w.events.size(); ++e)
            if (w.events[e].kind != EventKind::wrap) contact[w.events[e].id] = 1;
        const State<float>& s = w.state;
        pc.end_inside_obstacle = pc.end_below_ground = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const double x = s.x[i], y = s.y[i], vx = s.vx[i], vy = s.vy[i], ri = plan.props.radius[i];
            bool inside = false;
            for (std::size_t o = 0; o < plan.obstacles.size(); ++o) {
                const double dx = x - plan.obstacles.cx[o], dy = y - plan.obstacles.cy[o];
                const double d = std::hypot(dx, dy), overlap = double(plan.obstacles.radius[o]) + ri - d;
                pc.max_penetration = std::max(pc.max_penetration, overlap);
                if (d < plan.obstacles.radius[o]) inside = true;
                if (!(overlap > depth && vx * dx + vy * dy >= 0.0)) continue;
                const double d0 = std::hypot(x0[i] - plan.obstacles.cx[o], y0[i] - plan.obstacles.cy[o]);
                const bool entered = d0 > double(plan.obstacles.radius[o]) + ri;
                (!contact[i] && entered ? tunnel : wedge)[i] = 1;
            }
            pc.end_inside_obstacle += inside;
            pc.end_below_ground += y < ground;
            if (y < ground + ri - depth && vy >= 0.0) under[i] = 1;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        pc.rim_tunnels += tunnel[i];
        pc.wedged += wedge[i];
        pc.in_ground += under[i];
    }
    return pc;
}

struct Sweeps {
    std::vector<Row> ratio_rows, impact_rows;
};

Sweeps run_sweeps(const Sizes& z, Rng& rng) {
    Sweeps out;
    const std::vector<double> ratios = log_spaced(0.05, 20.0, z.ratios);
    const std::vector<double> impact_ratios{0.25, 1.0, 5.0};
    Progress progress("tunnelling", 8LL * z.ratios + 6LL * z.impacts);
    for (CollisionMode mode : {CollisionMode::discrete, CollisionMode::swept}) {
        for (double tol : {0.0, book_tolerance}) {
            for (double ratio : ratios) {
                out.ratio_rows.push_back(measure(mode, tol, false, ratio, 0.0, z.particles, rng));
                out.ratio_rows.push_back(measure(mode, tol, true, ratio, 0.0, z.beam_particles, rng));
                progress.tick(2);
            }
        }
        for (double ratio : impact_ratios) {
            for (int k = 0; k < z.impacts; ++k) {
                // The last point grazes the disc (b = 0.999 (R + r)); b = R + r itself misses.
                const double b = reach * std::min(0.999, double(k) / double(z.impacts - 1));
                out.impact_rows.push_back(measure(mode, 0.0, false, ratio, b, z.particles, rng));
                progress.tick();
            }
        }
    }
    return out;
}

template <class A>
void fields(A& a, TunnelCount& c) { a(c.hits, c.tunnelled, c.mismatches); }

template <class A>
void fields(A& a, Row& row) { a(row.mode, row.tol, row.beam, row.ratio, row.b, row.count, row.predicted); }

template <class A>
void fields(A& a, Sweeps& s) { a(s.ratio_rows, s.impact_rows); }

template <class A>
void fields(A& a, PresetCount& c) {
    a(c.end_inside_obstacle, c.end_below_ground, c.rim_tunnels, c.wedged, c.in_ground, c.max_penetration);
}

// Everything the study measures, from the sweep's two items.
struct Measured {
    Sweeps sw;
    Row control{}, at1{};
    double onset0 = 0.0, onset1 = 0.0;
    PresetCount book;
};

template <class A>
void fields(A& a, Measured& m) { a(m.sw, m.control, m.at1, m.onset0, m.onset1, m.book); }

// v dt/(2R) at which discrete collisions miss 1 % of a uniform beam (tol 0).
double beam_1pct_ratio() { return geometry::step_length_for_beam_fraction(reach, reach, 0.01) / (2.0 * R); }

void write_predictions(const StudyContext& ctx, StudySummary& s) {
    study_files::File f = study_files::open_table(ctx, s, "tunnelling-prediction-ratio.csv");
    std::fputs("ratio,head_on_tol0,beam_tol0,head_on_tol1,beam_tol1\n", f.get());
    for (double ratio : log_spaced(0.04, 25.0, 400)) {
        const double L = ratio * 2.0 * R;
        std::fprintf(f.get(), "%s,%s,%s,%s,%s\n", num(ratio).c_str(),
                     num(geometry::discrete_tunnel_probability(0.0, reach, reach, L)).c_str(),
                     num(geometry::beam_tunnel_fraction(reach, reach, L)).c_str(),
                     num(geometry::discrete_tunnel_probability(0.0, reach, reach + book_tolerance, L)).c_str(),
                     num(geometry::beam_tunnel_fraction(reach, reach + book_tolerance, L)).c_str());
    }
    study_files::File g = study_files::open_table(ctx, s, "tunnelling-prediction-impact.csv");
    std::fputs("b_over_reach,ratio_0.25,ratio_1,ratio_5\n", g.get());
    for (int k = 0; k < 400; ++k) {
        const double q = 0.9999 * double(k) / 399.0;
        std::fprintf(g.get(), "%s", num(q).c_str());
        for (double ratio : {0.25, 1.0, 5.0})
            std::fprintf(g.get(), ",%s",
                         num(geometry::discrete_tunnel_probability(q * reach, reach, reach, ratio * 2.0 * R)).c_str());
        std::fputs("\n", g.get());
    }
}

struct SweepFigures {
    double fixed_max_error = 0.0, beam_max_error = 0.0, beam_max_z = 0.0, swept_max = 0.0;
    long long mismatches = 0;
};

SweepFigures sweep_figures(const Sweeps& sw) {
    SweepFigures f;
    auto take = [&](const Row& w) {
        f.mismatches += w.count.mismatches;
        const double err = std::fabs(w.count.fraction() - w.predicted);
        if (w.mode == CollisionMode::swept) {
            f.swept_max = std::max(f.swept_max, w.count.fraction());
        } else if (w.beam) {
            f.beam_max_error = std::max(f.beam_max_error, err);
            const double se = standard_error(w);
            f.beam_max_z = std::max(f.beam_max_z, se > 0.0 ? err / se : (err > 0.0 ? INFINITY : 0.0));
        } else {
            f.fixed_max_error = std::max(f.fixed_max_error, err);
        }
    };
    for (const Row& w : sw.ratio_rows) take(w);
    for (const Row& w : sw.impact_rows) take(w);
    return f;
}

void plot_all(const StudyContext& ctx, StudySummary& s) {
    const std::string dir = ctx.out_dir + "/";
    study_files::plot(ctx, s, "tunnelling.gp", "tunnelling-ratio",
                      {{"panel", gp_string("ratio")},
                       {"data", gp_string(dir + "tunnelling-ratio.csv")},
                       {"prediction", gp_string(dir + "tunnelling-prediction-ratio.csv")}});
    study_files::plot(ctx, s, "tunnelling.gp", "tunnelling-impact",
                      {{"panel", gp_string("impact")},
                       {"data", gp_string(dir + "tunnelling-impact.csv")},
                       {"prediction", gp_string(dir + "tunnelling-prediction-impact.csv")}});
}

const char* derivation_note =
    "Discrete rule: respond when s = |p - c| - (R + r) <= tol at a step's START position and v.n < 0. "
    "Along +x, v.n < 0 exactly for x < cx, so only the first half of the chord of the widened disc "
    "(radius Rt = R + r + tol), of length h = sqrt(Rt^2 - b^2), counts. Start-of-step samples form a "
    "lattice of spacing L = v dt with a uniform random offset, so one falls in an interval of length h "
    "with probability min(1, h/L): P(tunnel) = 1 - min(1, h/L) for b < R + r. Head-on, tunnelling starts "
    "at L = Rt, step ratio v dt/(2R) = (R + r + tol)/(2R). Beam average over b uniform in [0, R + r): "
    "closed form with the antiderivative of sqrt(Rt^2 - b^2). Swept: the segment of each step is tested "
    "exactly, so nothing tunnels.";

}  // namespace

namespace {

std::string g4(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

void add_findings(StudySummary& s, double onset_predicted, double ratio5_predicted) {
    s.findings.push_back("Discrete collisions start to miss a head-on obstacle at a step ratio v·dt/(2R) of " +
                         s.text("discrete_onset_ratio_head_on", 4) + " (predicted (R + r)/(2R) = " +
                         g4(onset_predicted) + "); at a ratio of 5, " + s.text("discrete_tunnel_fraction_ratio5") +
                         " of head-on particles pass straight through (predicted " + g4(ratio5_predicted) + ").");
    s.findings.push_back("The geometric prediction from the first half-chord and the step length matches the measured "
                         "tunnel fraction to " + s.text("discrete_max_abs_error", 2) +
                         " at every speed and impact parameter; swept collisions never tunnel (largest fraction " +
                         s.text("swept_tunnel_fraction_max") + ").");
    s.findings.push_back("In the book-text preset " + s.text("book_text_rim_tunnels") +
                         " particles pass through an obstacle's rim without a response and " +
                         s.text("book_text_wedged") + " are left inside an obstacle after a contact (deepest overlap " +
                         s.text("book_text_max_obstacle_penetration") + " m).");
    s.explanation =
        "A discrete collision test only looks at where a particle is at the start of each step. Between two "
        "samples the particle moves v·dt; if that is longer than the part of the obstacle the test can see (the "
        "half of the chord before the closest approach, because the test also requires the particle to be moving "
        "towards the obstacle), some particles are never seen inside it and pass straight through. For a head-on "
        "hit this starts when v·dt exceeds R + r, a step ratio v·dt/(2R) of " + s.text("discrete_onset_ratio_head_on", 3) +
        " here; glancing hits tunnel earlier because their chord is shorter, so the head-on bound v·dt <= R + r "
        "still lets 1 - pi/4 = 21 % of passes spread evenly over the obstacle through. To choose: for at most 1 % "
        "missed, keep v_max·dt <= " + s.text("beam_miss_1pct_step_ratio", 3) + " (R + r) (0.1 %: " +
        s.text("beam_miss_0_1pct_step_ratio", 3) + " (R + r)), with v_max the scene's largest speed and R the "
        "smallest obstacle's radius; for the book's particle falling at its terminal speed past a 20 m obstacle "
        "that is dt <= " + s.text("dt_miss_1pct_terminal_speed", 3) + " s. Or use swept collisions, which find the "
        "exact time of contact on the step's path and never tunnel at any speed.";
}

}  // namespace

StudySummary run_tunnelling_study(const StudyContext& ctx) {
    const Sizes z = sizes_for(ctx.quick);
    StudySummary s;

    // The runs draw from one generator in turn (their phases and impact parameters), so
    // they are one item of the sweep; the preset count, which draws nothing, is the other.
    const std::vector<Measured> parts = ctx.sweep->map<Measured>(2, [&](std::size_t i) {
        Measured m;
        if (i == 1) {
            m.book = count_book_text_escapes();
            return m;
        }
        Rng rng = make_rng(ctx.seed, RngStream::study);
        m.sw = run_sweeps(z, rng);
        m.control = measure(CollisionMode::discrete, 0.0, false, 5.0, 0.0, z.particles, rng);
        m.onset0 = measured_onset(0.0, z.onset_particles, rng);
        m.onset1 = measured_onset(book_tolerance, z.onset_particles, rng);
        m.at1 = measure(CollisionMode::discrete, 0.0, true, beam_1pct_ratio(), 0.0, 5 * z.beam_particles, rng);
        return m;
    });
    if (ctx.sweep->partial()) return s;
    const Sweeps& sw = parts[0].sw;
    {
        study_files::File f = study_files::open_table(ctx, s, "tunnelling-ratio.csv");
        write_rows(f.get(), sw.ratio_rows);
        study_files::File g = study_files::open_table(ctx, s, "tunnelling-impact.csv");
        write_rows(g.get(), sw.impact_rows);
    }
    write_predictions(ctx, s);

    const Row& control = parts[0].control;
    const double onset0 = parts[0].onset0, onset1 = parts[0].onset1;
    const double pred0 = geometry::head_on_onset_ratio(R, r, 0.0);
    const double pred1 = geometry::head_on_onset_ratio(R, r, book_tolerance);
    const PresetCount& book = parts[1].book;
    const SweepFigures f = sweep_figures(sw);

    s.add("discrete_max_abs_error", f.fixed_max_error, "1",
          "max |measured - predicted| discrete tunnel fraction over the fixed-b sweeps (step ratio at b = 0, "
          "tol 0 and 1 m; b sweep at ratios 0.25, 1, 5); stratified phases bound it by 2/N");
    s.add("discrete_beam_max_abs_error", f.beam_max_error, "1",
          "max |measured - predicted| discrete tunnel fraction of the beams (b uniform in [0, R + r)), tol 0 and 1 m");
    s.add("discrete_beam_max_z", f.beam_max_z, "1",
          "the same beam error in binomial standard errors of the prediction (max over the sweep)");
    s.add("swept_tunnel_fraction_max", f.swept_max, "1",
          "largest tunnel fraction of swept collisions over every speed, b and tolerance (must be 0)");
    s.add("classification_mismatches", double(f.mismatches), "1",
          "particles whose velocity-based (no change) and event-based (no obstacle event with vn_in < 0) "
          "classifications disagree, over all sweeps");
    s.add("discrete_onset_ratio_head_on", onset0, "1",
          "measured smallest step ratio v dt/(2R) at which a head-on particle (b = 0, tol 0) tunnels; predicted "
          "(R + r)/(2R) = " + num(pred0));
    s.add("discrete_onset_relative_error", std::max(std::fabs(onset0 / pred0 - 1.0), std::fabs(onset1 / pred1 - 1.0)),
          "1", "max over tol 0 and 1 m of |measured/predicted - 1| head-on onset ratio (stratified phases bound it by 1/(N-1))");
    s.add("discrete_tunnel_fraction_ratio5", control.count.fraction(), "1",
          "positive control: discrete head-on tunnel fraction at v dt/(2R) = 5 (predicted " +
              num(control.predicted) + "); must be > 0");
    s.add("book_text_rim_tunnels", double(book.rim_tunnels), "1",
          "book-text preset, 30 s: particles that overlapped an obstacle by > 1 mm while moving away from its "
          "centre after a step with no contact: passing through its rim with no response");
    s.add("book_text_wedged", double(book.wedged), "1",
          "book-text preset: the other particles left overlapping an obstacle by > 1 mm while moving away: after a "
          "contact (snapped out of one surface into another) or already inside at the step's start");
    s.add("book_text_receding_in_ground", double(book.in_ground), "1",
          "book-text preset: particles > 1 mm below the contact line y = G + r while moving up (vy >= 0)");
    s.add("book_text_end_inside_obstacle", double(book.end_inside_obstacle), "1",
          "book-text preset: particles whose centre is inside an obstacle's disc (|p - c| < R) at t_end = 30 s "
          "(includes ordinary within-step penetration that the next step resolves)");
    s.add("book_text_end_below_ground", double(book.end_below_ground), "1",
          "book-text preset: particles whose centre is below the ground plane (y < 100 m) at t_end "
          "(includes ordinary within-step penetration that the next step resolves)");
    s.add("book_text_max_obstacle_penetration", book.max_penetration, "m",
          "book-text preset: deepest overlap R + r - |p - c| of a particle and an obstacle at any sample");

    // The step for a missed share of a uniform beam (tol 0), and the beam measured there.
    const double L1 = geometry::step_length_for_beam_fraction(reach, reach, 0.01);
    const double L01 = geometry::step_length_for_beam_fraction(reach, reach, 0.001);
    const Row& at1 = parts[0].at1;
    // The book's particle (m = 1 kg, r = 0.1 m, rho 1.23, Cd 0.6) at its terminal speed sqrt(m g / k).
    const double k_drag = 0.5 * 1.23 * (3.14159265358979323846 * r * r) * 0.6;
    const double v_terminal = std::sqrt(1.0 * 9.8 / k_drag);
    s.add("beam_miss_1pct_step_ratio", L1 / reach, "1",
          "v dt/(R + r) at which discrete collisions miss 1 % of a beam spread uniformly over the impact parameter "
          "(tol 0): the integral of max(0, 1 - sqrt(1 - beta^2)/rho) over beta in [0, 1] equals 0.01");
    s.add("beam_miss_0_1pct_step_ratio", L01 / reach, "1", "the same for 0.1 % missed");
    s.add("beam_miss_1pct_measured", at1.count.fraction(), "1",
          "measured missed share of a uniform beam of " + std::to_string(5 * z.beam_particles) +
              " particles at the 1 % step ratio (binomial standard error " + num(standard_error(at1)) + ")");
    s.add("dt_miss_1pct_terminal_speed", L1 / v_terminal, "s",
          "dt for 1 % missed past a 20 m obstacle for the book's particle at its terminal speed " + num(v_terminal) +
              " m/s (m = 1 kg, r = 0.1 m, rho = 1.23 kg/m^3, Cd = 0.6)");
    s.add("dt_miss_0_1pct_terminal_speed", L01 / v_terminal, "s", "the same for 0.1 % missed");

    s.extra["derivation"] = derivation_note;
    s.extra["setup"] = "R = 20 m, r = 0.1 m, obstacle mass inf, dt = 0.1 s, integrator symplectic, response impulse, "
                       "no gravity/drag/wind; particles along +x; tol 0 (book text) and 1 m (book code)";
    s.extra["particles_per_point"] = z.particles;
    s.extra["particles_per_beam_point"] = z.beam_particles;
    s.extra["onset_ratio_tol1_measured"] = onset1;
    s.extra["onset_ratio_tol1_predicted"] = pred1;
    s.extra["ratio5_predicted"] = control.predicted;

    add_findings(s, pred0, control.predicted);
    plot_all(ctx, s);
    return s;
}

}  // namespace eulerlab
