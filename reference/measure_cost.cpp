// eulerlab_reference_cost: what the reference costs per particle, and how well its
// solvers agree, on the book-text preset (scenes/book-text.toml, computed in double;
// t_end 30 s, samples every 0.1 s).
//
//   eulerlab_reference_cost [--particles N] [--threads T] [--seed S] [--solvers a,b,...]
//                           [--rtols r1,r2,...] [--scene NAME]
//
// For each solver and rtol (default 1e-8, 1e-10, 1e-12; atol 1e-12): CPU microseconds per particle (the whole
// 30 s run), steps, right-hand side and root-function evaluations, re-initialisations
// and events per particle; the maximum position error against the tightest run of the
// other solver family (GSL rk8pd at rtol 1e-13 for CVODE, CVODE Adams at 1e-13 for GSL);
// (max and rms over particles and samples) and the error estimate (the same solver at
// rtol/100, atol/100: max); below each row, the re-initialisations per particle by cause
// (ReferenceStats::restarts_*). --scene NAME takes scenes/NAME.toml instead of book-text
// (in double, the same 30 s and samples).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "reference/compare.h"
#include "reference/reference.h"
#include "sim/plan.h"
#include "sim/scene.h"
#include "sim/scene_toml.h"

namespace {

using namespace eulerlab;

// A shipped scene (the book-text preset by default) in double, with its first N particles.
Scene book_text_like(const std::string& name, int particles, std::uint64_t seed) {
    return load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/" + name + ".toml",
                           {"run.scalar=\"double\"", "particles.count=" + std::to_string(particles),
                            "run.seed=" + std::to_string(seed)});
}

struct Args {
    int particles = 1000;
    int threads = 1;
    std::uint64_t seed = 1;
    std::string scene = "book-text";
    std::vector<ReferenceSolver> solvers{ReferenceSolver::cvode_adams, ReferenceSolver::gsl_rk8pd,
                                         ReferenceSolver::arkode_erk, ReferenceSolver::cvode_bdf};
    std::vector<double> rtols{1e-8, 1e-10, 1e-12};
};

[[noreturn]] void usage() {
    std::fprintf(stderr, "usage: eulerlab_reference_cost [--particles N] [--threads T] [--seed S] [--solvers a,b] "
                         "[--rtols r1,r2] [--scene NAME]\n");
    std::exit(2);
}

// The items of a comma-separated list, each parsed by `item` (which exits on a bad one).
template <class T, class F>
std::vector<T> parse_list(const std::string& list, F item) {
    std::vector<T> out;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = list.find(',', start);
        out.push_back(item(list.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

std::vector<ReferenceSolver> parse_solvers(const std::string& list) {
    return parse_list<ReferenceSolver>(list, [](const std::string& name) {
        const std::optional<ReferenceSolver> s = parse_reference_solver(name);
        if (!s) {
            std::fprintf(stderr, "eulerlab_reference_cost: unknown solver '%s'\n", name.c_str());
            std::exit(2);
        }
        return *s;
    });
}

// "1e-8,1e-10": positive numbers.
std::vector<double> parse_rtols(const std::string& list) {
    return parse_list<double>(list, [](const std::string& item) {
        char* end = nullptr;
        const double r = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0' || !(r > 0.0)) {
            std::fprintf(stderr, "eulerlab_reference_cost: bad rtol '%s'\n", item.c_str());
            std::exit(2);
        }
        return r;
    });
}

Args parse(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        const bool has_value = i + 1 < argc;
        if (!std::strcmp(argv[i], "--particles") && has_value) a.particles = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--threads") && has_value) a.threads = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--seed") && has_value) a.seed = std::strtoull(argv[++i], nullptr, 10);
        else if (!std::strcmp(argv[i], "--solvers") && has_value) a.solvers = parse_solvers(argv[++i]);
        else if (!std::strcmp(argv[i], "--rtols") && has_value) a.rtols = parse_rtols(argv[++i]);
        else if (!std::strcmp(argv[i], "--scene") && has_value) a.scene = argv[++i];
        else usage();
    }
    if (a.particles < 1 || a.threads < 1) {
        std::fprintf(stderr, "eulerlab_reference_cost: --particles and --threads must be >= 1\n");
        std::exit(2);
    }
    return a;
}

ReferenceOptions options(ReferenceSolver s, double rtol, int threads) {
    ReferenceOptions o;
    o.solver = s;
    o.rtol = rtol;
    o.atol = 1e-12;
    o.threads = threads;
    return o;
}

}  // namespace

int main(int argc, char** argv) {
    const Args args = parse(argc, argv);
    const Plan<double> plan = compile_plan<double>(book_text_like(args.scene, args.particles, args.seed));
    const std::vector<double> times = uniform_sample_times(30.0, 0.1);
    const double n = static_cast<double>(plan.particle_count());
    std::printf("%s in double: %zu particles, %zu obstacles, t_end 30 s, %zu samples, automatic max step %.4f s\n", args.scene.c_str(),
                plan.particle_count(), plan.obstacles.size(), times.size(), automatic_max_step(plan, 30.0));
    try {
        // The tightest runs, each the other family's yardstick.
        const ReferenceResult cvode_ref = integrate_reference(plan, times, options(ReferenceSolver::cvode_adams, 1e-13, args.threads));
        const ReferenceResult gsl_ref = integrate_reference(plan, times, options(ReferenceSolver::gsl_rk8pd, 1e-13, args.threads));
        const TrajectoryError between = compare_trajectories(cvode_ref.trajectory, gsl_ref.trajectory, plan.world);
        std::printf("cvode_adams vs gsl_rk8pd, both at rtol 1e-13: max %.3e m, rms %.3e m, max velocity %.3e m/s\n\n",
                    between.max_position_error, between.rms_position_error, between.max_velocity_error);
        std::printf("%-12s %7s %10s %8s %9s %9s %8s %7s %11s %11s %11s\n", "solver", "rtol", "us/part", "steps", "rhs",
                    "roots", "reinits", "events", "vs_other_m", "vs_oth_rms", "estimate_m");
        for (ReferenceSolver s : args.solvers) {
            const ReferenceResult& yardstick = s == ReferenceSolver::gsl_rk8pd ? cvode_ref : gsl_ref;
            for (double rtol : args.rtols) {
                try {
                    const ReferenceOptions o = options(s, rtol, args.threads);
                    const ReferenceResult r = integrate_reference(plan, times, o);
                    const TrajectoryError e = compare_trajectories(r.trajectory, yardstick.trajectory, plan.world);
                    const ReferenceStats& st = r.stats;
                    std::printf("%-12s %7.0e %10.1f %8.0f %9.0f %9.0f %8.1f %7.1f %11.3e %11.3e ", to_string(s), rtol,
                                1e6 * st.cpu_seconds / n, st.steps / n, st.rhs_evals / n, st.root_evals / n,
                                st.reinits / n, st.events / n, e.max_position_error, e.rms_position_error);
                    std::fflush(stdout);
                    const ReferenceErrorEstimate est = reference_error_estimate(plan, times, o, r);
                    std::printf("%11.3e\n", est.max_position_error);
                    const long by_cause = st.restarts_obstacle + st.restarts_ground + st.restarts_wrap +
                                          st.restarts_contacts + st.restarts_placed + st.restarts_repeat_root +
                                          st.restarts_unchanged;
                    std::printf("  restarts/particle: obstacle %.2f, ground %.2f, wrap %.2f, contacts %.2f, placed %.2f, "
                                "repeated root %.2f, unchanged %.2f, solver recoveries %.2f\n",
                                st.restarts_obstacle / n, st.restarts_ground / n, st.restarts_wrap / n,
                                st.restarts_contacts / n, st.restarts_placed / n, st.restarts_repeat_root / n,
                                st.restarts_unchanged / n, (st.reinits - by_cause) / n);
                } catch (const ReferenceFailure& f) {
                    // A solver that cannot meet a tolerance says so; the table goes on.
                    std::printf("failed: %s\n", f.what());
                }
                std::fflush(stdout);
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "eulerlab_reference_cost: %s\n", e.what());
        return 3;
    }
    return 0;
}
