// The timestep budget of a scene (issue 10, item 11): per integrator and collision mode,
// the largest dt each of three limits allows at a tolerance, and the smallest of them,
// the table a game developer wants on one screen before any sweep:
//  - stability: explicit stages under quadratic drag decay a perturbation along the
//    motion at the rate 2k|q|/m (sim/drag_scale.h), q the speed relative to the air, and
//    stay stable while dt·2k|q|/m lies in the real stability interval of the scheme
//    (Euler, symplectic Euler, the book's scheme and Heun: 2; RK4: 2.7853), so
//    dt <= interval·m/(2 k q_max) with q_max = v_max + |wind| over the scene's run (the
//    fastest speed of the reference, not the equilibrium speed v_eq: a falling particle
//    passes faster speeds on its way) and the smallest m/k of the scene's particles. The
//    implicit drag, the drag-limited substeps and the error-controlled adaptive
//    integrator have no such limit;
//  - tunnelling: discrete collisions miss at most the share `miss` of passes spread
//    uniformly over the impact parameter at v_max (the criterion (b) of studies/tune.h):
//    dt <= L_miss / v_max; none for swept and split collisions;
//  - accuracy: dt <= (tol/C)^(1/p), err = C·dt^p fitted by least squares in log-log to a
//    short pilot on the scene itself (the same particles and reference as the sweep, at
//    a few dt of the ladder: the max position error of each), so C and p are the
//    scene's, contacts included. No limit is given when the pilot shows no convergence
//    (p below 0.1, or fewer than two finished runs), unless every pilot error is within
//    the tolerance (then the pilot's largest dt, a lower bound).
#pragma once

#include <string>
#include <vector>

#include "sim/plan.h"
#include "sim/scene.h"

namespace eulerlab {

// The real stability interval of an integrator for a decaying mode (inf: none).
double stability_interval(IntegratorKind k);

// Stability dt of integrator k for the plan's particles at speed v_max (inf without drag).
double stability_dt(const Plan<double>& plan, IntegratorKind k, double v_max);

// err = C·dt^p through the points (dt, err) with err finite and > 0.
struct AccuracyFit {
    double c = 0.0, p = 0.0;
    int points = 0;
    bool converges = false;  // p >= min_converged_order from at least two points
};
inline constexpr double min_converged_order = 0.5;  // half the lowest order of the integrators
AccuracyFit fit_accuracy(const std::vector<std::pair<double, double>>& dt_error);

// (tol/C)^(1/p); NaN when the fit does not converge.
double accuracy_dt(const AccuracyFit& fit, double tolerance);

struct BudgetLine {
    IntegratorKind integrator = IntegratorKind::book;
    CollisionMode collisions = CollisionMode::discrete;
    ScalarKind scalar = ScalarKind::f64;
    double stability = 0.0, tunnelling = 0.0;  // s (inf: no limit)
    AccuracyFit fit;
    std::vector<double> accuracy;              // s, per tolerance (NaN: unknown)
    std::vector<double> smallest;              // s, per tolerance: min of the three (NaN when accuracy is unknown)
    std::vector<std::string> limit;            // per tolerance: stability, tunnelling, accuracy ("accuracy, at
                                               // least": every pilot error within it), or unknown
};

struct TimestepBudget {
    std::vector<double> tolerances{1.0, 0.01, 0.001};  // m
    std::vector<double> pilot_dt;                       // s
    double max_speed = 0.0;                             // m/s
    double miss = 0.01;
    std::vector<BudgetLine> lines;
};

// A line from its limits and the pilot's (dt, max error) points.
BudgetLine budget_line(IntegratorKind k, CollisionMode m, ScalarKind x, double stability, double tunnelling,
                       const std::vector<std::pair<double, double>>& pilot, const std::vector<double>& tolerances);

std::string budget_text(const TimestepBudget& b);      // aligned table for a terminal, with its legend
std::string budget_markdown(const TimestepBudget& b);  // the same as a Markdown table
std::string budget_csv(const TimestepBudget& b);
// The header and rows of the table (for the report's HTML).
std::vector<std::string> budget_head(const TimestepBudget& b);
std::vector<std::vector<std::string>> budget_rows(const TimestepBudget& b);
std::string budget_legend(const TimestepBudget& b);

}  // namespace eulerlab
