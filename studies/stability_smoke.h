// The stability study's stiff-drag part (studies/stability.cpp calls it): a light
// particle (smoke, m = 1 g, r = 5 cm) in strong drag, where explicit steps lose the
// equilibrium. Scans over dt (no bisection from a guess: every transition the grid sees
// is found and then located between its two grid points), the bifurcation diagram of the
// book scheme's drag map, the real-axis stability functions |R(z)|, the relative wind,
// and the stable options (implicit drag, drag-limited substeps) at dt = 0.1 and 1 s.
//
// Notation, as in the findings: k = ½ ρ Cd A (kg/m, A = π r²) is the drag constant of
// F = -k |q| q on the velocity q relative to the air; v_eq is the equilibrium (relative)
// speed at which drag balances the constant forces F0 (weight, and the book's wind,
// which is a constant force): k v_eq² = |F0|. Linearised there, drag decays a
// perturbation along the motion at the rate |λ| = 2 k v_eq / m (across it: k v_eq / m).
#pragma once

#include <memory>

#include "studies/progress.h"
#include "studies/study.h"

namespace eulerlab::stability_smoke {

struct Sizes {
    int scan_points = 0;             // dt grid over [0.5, 3] times the linear limit
    long long probe_steps = 0;       // steps of the perturbation probe
    long long from_rest_steps = 0;   // steps of a run from rest (the transient before the attractor)
    int attractor_samples = 0;       // speeds kept after the transient, per dt
    double t_run = 0.0;              // s: the stable-option runs
};
Sizes sizes_for(bool quick);

// Progress ticks that run() makes.
long long ticks();

// Runs the scans and runs, writes the tables and plots into ctx.out_dir, adds the
// figures and findings to s. Returns the book's linear limit m/(k v_eq) in the book's
// wind (s), for the study's plain-words explanation.
// The runs (items of `sweep`), then their tables, plots and figures; write returns the
// linear stability limit of the book's scheme for the smoke in the book's wind (s).
struct Measured;
std::shared_ptr<const Measured> measure(const Sizes& z, Sweep& sweep, Progress& progress);
double write(const StudyContext& ctx, StudySummary& s, const Sizes& z, const Measured& m);

}  // namespace eulerlab::stability_smoke
