// Tuning (DESIGN.md §4, study 5): for a scene and a position tolerance, the cheapest
// integrator, timestep, collision mode (and arithmetic, when asked) that stay stable, do
// not tunnel and meet the tolerance against the reference, with what each costs.
//
// The search, per configuration (integrator x collisions x arithmetic; the book's scheme
// with its one-step impact force, the others with the impulse response):
//  - candidates dt = s/k from a ladder of divisors k (1, 2, 4, 5, 10, ...), s the
//    scene's run.dt (the output spacing), so every candidate lands on the samples the
//    reference is compared at; tried from the largest dt down, stopping at the first
//    that passes (the largest passing dt of the ladder), at an error floor that a smaller
//    dt does not lower, or at a run over the cost budget;
//  - a candidate passes when
//      (a) the run stays finite and bounded (RunOutcome::instability),
//      (b) discrete collisions miss at most the share `miss` (default 1 %) of passes
//          spread uniformly in impact parameter, at v_max, for every obstacle with the
//          smallest particle: the beam tunnel fraction of studies/study_geometry.h at
//          step length v_max·dt, v_max the largest speed of the reference run (samples
//          and impact speeds). The discrete rule sees only the first half-chord, so a
//          head-on bound v_max·dt <= R + r + tol still lets 1 - pi/4 = 21 % of a uniform
//          beam through; 1 % needs v_max·dt <= 0.24 (R + r) (tol = 0). Void for swept
//          and split collisions, and for the ground (a half-plane test catches every particle below it);
//      (c) the max position error over all particles and samples against the reference
//          is <= the tolerance;
//    and the next smaller candidate passes too (TuneOptions::confirm);
//  - costs are counted work priced by the fixed cost model of studies/work_cost.h (work
//    units, wu, per particle per simulated second), so every decision is the same on any
//    machine under any load; the CPU time of the stepping is measured beside it and
//    reported (the minimum of a few repetitions for the candidates that answer a
//    tolerance), never decided on;
//  - a run whose work exceeds max_cost_factor x the reference's (in the same units) is
//    abandoned, with the smaller dt of that configuration (they would cost more still).
//    Integrators with a fixed work per step are abandoned before they run (their work is
//    known); substep and adaptive are stopped in the run loop at the first outer step past
//    the budget (RunOptions::keep_going), deterministically.
// The reference is CVODE at rtol 1e-10 with its own error estimate (the same run at a
// 100x tighter tolerance); a tolerance below 10x that estimate is refused, because the
// reference could not tell a passing run from a failing one.
#pragma once

#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/reference.h"
#include "sim/scene.h"
#include "studies/timestep_budget.h"
#include "studies/work_cost.h"

namespace eulerlab {

struct TuneSweep;
class Sweep;

struct TuneOptions {
    // Particles simulated: the first N in scene order (explicit ones, then generated).
    // 0: all when the scene has at most auto_particle_limit, else the first that many.
    int particles = 0;
    int auto_particle_limit = 100;
    double t_end = 0.0;                        // s; 0: the scene's run.t_end
    std::vector<int> divisors{1, 2, 4, 5, 10, 20, 40, 50, 100, 200, 400, 500, 1000};  // dt = s/k
    std::vector<IntegratorKind> integrators{IntegratorKind::book,     IntegratorKind::euler,
                                            IntegratorKind::symplectic, IntegratorKind::heun,
                                            IntegratorKind::rk4,      IntegratorKind::adaptive,
                                            IntegratorKind::implicit, IntegratorKind::substep};
    bool swept = true;                         // also try swept collisions (not for book) when contacts exist
    bool split = true;                         // also try split collisions (not for book) when contacts exist
    std::vector<ScalarKind> scalars;           // arithmetic to try; empty: the scene's run.scalar
    bool whole_ladder = false;                 // measure every candidate, not only down to the first pass
    // Stop a configuration when its error has reached a floor that a smaller dt does not
    // remove: the rms position error at dt is above plateau_ratio x the smallest rms error
    // at plateau_span x dt or more (a first-order scheme would have cut it 20x). The rms,
    // not the max, and a wide span, because the error of a scene with contacts jumps with
    // the phase of each contact within its step: 10x in dt can leave it unchanged.
    double plateau_ratio = 0.5;
    double plateau_span = 20.0;
    // A dt counts as passing only when the next smaller candidate passes too: in a chaotic
    // scene the max error over many particles is not monotone in dt, and one lucky dt
    // between two failing ones is not a setting to ship. (The smallest candidate of the
    // ladder has nothing to confirm it and counts alone.)
    bool confirm = true;
    int repetitions = 3;                       // timed runs of a passing candidate; the cost is their minimum
    double refuse_factor = 10.0;               // tolerance must be >= this x the reference's error estimate
    double miss = 0.01;                        // criterion (b): share of a uniform beam discrete collisions may miss
    // A candidate whose counted work is more than this many times the reference's is
    // abandoned, and so are the smaller dt of its configuration (they cost more still):
    // the reference itself would then be the cheaper way to that accuracy.
    double max_cost_factor = 10.0;
    // The book's scheme (integrator book, force response) also in these arithmetics, beside
    // `scalars` (the tuning study: the book's own arithmetic, listing).
    std::vector<ScalarKind> book_scalars;
    ReferenceOptions reference;                // rtol 1e-10, CVODE Adams
    // The timestep budget (studies/timestep_budget.h): its tolerances, and the divisors of
    // the pilot runs that estimate each configuration's C and p (reused by the sweep).
    std::vector<double> budget_tolerances{1.0, 0.01, 0.001};
    std::vector<int> pilot_divisors{5, 10, 20};
    // Called with the sweep once the reference, the criteria and the budget are known,
    // before the ladder is swept (`eulerlab tune` prints the budget there).
    std::function<void(const TuneSweep&)> on_budget;
    // Runs the configurations (studies/sweep.h): in parallel, one shard's share, or
    // replayed from shard records; nullptr: in parallel, here. A shard's sweep holds only
    // its configurations' candidates, and no budget (on_budget is not called).
    Sweep* sweep = nullptr;
};

// A tolerance the reference cannot resolve, or a bad tolerance or option.
struct TuneRefused : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

// One candidate dt of one configuration.
struct TuneCandidate {
    int divisor = 1;
    double dt = 0.0;                           // s
    bool smallest = false;                     // the last rung of the ladder
    bool stable = true;
    std::string instability;                   // where and why, when unstable
    double step_length = 0.0;                  // m: v_max·dt
    double missed_share = 0.0;                 // of a uniform beam at v_max, worst obstacle (0: swept or none)
    bool tunnel_safe = true;                   // criterion (b)
    bool abandoned = false;                    // work over the budget: stopped at t_reached, error unknown
    double t_reached = 0.0;                    // s
    double max_position_error = 0.0;           // m, over all particles and samples (inf when unstable)
    double rms_position_error = 0.0;           // m
    RunWork work;                              // counted (of the whole run; up to t_reached when abandoned)
    double cost = 0.0;                         // wu per particle per simulated second (work_cost.h; a lower
                                               // bound when stopped in the run)
    double cpu_measured = NAN;                 // measured CPU s per particle per simulated second (NaN: not run)
    int timed_runs = 0;                        // runs cpu_measured is the minimum of
    bool passes(double tolerance) const {
        return !abandoned && stable && tunnel_safe && max_position_error <= tolerance;
    }
};

// Why the search of a configuration ended.
enum class TuneStop { passed, plateau, cost, ladder_end };

struct TuneConfig {
    IntegratorKind integrator = IntegratorKind::book;
    CollisionMode collisions = CollisionMode::discrete;
    ResponseMode response = ResponseMode::force;
    ScalarKind scalar = ScalarKind::f32;
    std::vector<TuneCandidate> candidates;     // in the order tried: dt descending
    std::vector<TuneCandidate> pilot;          // the budget's pilot runs (TuneOptions::pilot_divisors)
    TuneStop stop = TuneStop::ladder_end;
    std::string label() const;                 // e.g. "rk4/swept/double"
    // Candidate j passes at the tolerance, confirmed by candidate j + 1 when asked.
    bool passes_at(std::size_t j, double tolerance, bool confirm) const;
};

// Everything measured for a scene: the reference, and every configuration's candidates.
struct TuneSweep {
    std::string scene;                         // source name
    std::size_t particles = 0, particles_in_scene = 0;
    double t_end = 0.0;                        // s
    double spacing = 0.0;                      // s: output spacing s, the ladder's top
    std::vector<ScalarKind> scalars;           // tried
    bool confirm = true;                       // TuneOptions::confirm
    double plateau_ratio = 0.0, plateau_span = 0.0;  // TuneOptions' stopping rule
    std::size_t obstacles = 0;
    bool has_contacts = false;
    double reference_rtol = 0.0;
    double reference_error = 0.0;              // m: the reference against itself at rtol/100
    ReferenceStats reference_stats;            // the reference run's counters (and its measured CPU)
    double reference_cost = 0.0;               // wu per particle per simulated second
    double reference_cpu_measured = 0.0;       // measured CPU s per particle per simulated second
    double max_speed = 0.0;                    // m/s: v_max of the reference run
    double detection_length = 0.0;             // m: min over particles and obstacles of R + r + tol (inf: none)
    double miss = 0.0;                         // criterion (b)'s share
    double max_step_length = 0.0;              // m: the longest v_max·dt that meets it (inf: no obstacles)
    std::vector<std::pair<double, double>> reaches;  // (R + r, R + r + tol) per obstacle, r the smallest particle
    double min_tolerance = 0.0;                // m: refuse_factor x reference_error
    double max_cost_factor = 0.0;              // the budget in reference costs
    double max_cost = 0.0;                     // wu per particle per simulated second: the budget
    std::vector<TuneConfig> configs;
    TimestepBudget budget;                     // per configuration, in configs' order
};

// The answer for one configuration at one tolerance.
struct TuneRow {
    std::size_t config = 0;                    // index into TuneSweep::configs
    std::optional<std::size_t> passing;        // index of the largest passing candidate
    std::string limited_by;                    // why not a larger dt (or why none passed)
    std::size_t best = 0;                      // candidate with the smallest error
};

struct TuneResult {
    TuneSweep sweep;                           // what the answer was read from
    double tolerance = 0.0;                    // m
    std::vector<TuneRow> rows;                 // one per configuration, in sweep order
    std::optional<std::size_t> recommended;    // row of the cheapest passing configuration
    std::optional<std::size_t> book;           // row of the book's own scheme
    std::size_t best = 0;                      // row with the smallest error of all (when none passes)
    std::string summary;                       // the recommendation in one sentence
};

// Runs the reference and the candidates. Every candidate larger than the first that
// passes the smallest of `tolerances` is measured (all of them with whole_ladder).
// Throws TuneRefused when that tolerance is below min_tolerance or not positive, and
// ReferenceFailure when the reference cannot integrate the scene.
TuneSweep sweep_scene(const Scene& scene, const std::vector<double>& tolerances, const TuneOptions& opt);

// The same for several scenes at once, each swept as sweep_scene sweeps it alone (the same
// results): their runs share the parallel sweeps (one of the references, one of every
// scene's pilots, one of every scene's ladders, the heaviest started first), so that
// one scene's last long ladder does not run alone while the next scene waits.
std::vector<TuneSweep> sweep_scenes(const std::vector<Scene>& scenes, const std::vector<double>& tolerances,
                                    const TuneOptions& opt);

// The answer at one tolerance from a sweep that covered it (tolerance >= the smallest
// tolerance the sweep was run for; a larger one needs no new runs).
TuneResult evaluate_sweep(const TuneSweep& sweep, double tolerance);

// sweep_scene and evaluate_sweep at one tolerance.
TuneResult tune_scene(const Scene& scene, double tolerance_m, const TuneOptions& opt);

// The scene as tuned: its first n particles (scene order) and every obstacle, written
// out as explicit entries so that the layout drawn for the whole scene is kept.
Scene with_first_particles(const Scene& scene, std::size_t n);

// Presentation, shared by `eulerlab tune` and the tuning study.
std::string criterion_text(const TuneSweep& sweep);      // the three criteria, with the numbers
std::string tune_table_text(const TuneResult& r);         // aligned table for a terminal
std::string tune_markdown(const TuneResult& r, const std::string& title);  // a "## title" section
nlohmann::json to_json(const TuneResult& r);

}  // namespace eulerlab
