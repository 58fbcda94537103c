// Restitution study, part 4: energy at e = 1 as an ensemble over the phase of the impact
// within the step. One ball (m = 1 kg, r = 0.1 m, gravity only, ground y = 100 m, e = 1)
// dropped from 10 m above the contact line with v0 = -k g dt/16, k = 0..15, so that the
// bounces fall at 16 phases of the step; dt = 0.01 s, 300 s (about 105 bounces). For each
// integrator, collision mode and response: the relative change of KE + PE at the highest
// sample of the last arc, its minimum, median and maximum over the 16 phases. (A single
// drop from rest is degenerate: every velocity is a whole multiple of g dt and every
// contact sample lies exactly on the contact line.)
#pragma once

#include <cstdio>
#include <vector>

#include "sim/scene.h"
#include "studies/study.h"
#include "studies/sweep.h"

namespace eulerlab {

struct EnergyEnsemble {
    IntegratorKind integrator;
    CollisionMode collisions;
    ResponseMode response;
    std::vector<double> change;    // per phase: (E - E0)/E0 at the top of the last arc
    double min = 0, median = 0, max = 0;
    std::size_t fewest_bounces = 0;  // over the phases
    std::string label() const;     // e.g. "rk4/split/impulse"
};

// The ensembles are independent runs: items of `sweep` (studies/sweep.h).
std::vector<EnergyEnsemble> energy_ensembles(double dt, double t_end, Sweep& sweep);

template <class A>
void fields(A& a, EnergyEnsemble& e) {
    a(e.integrator, e.collisions, e.response, e.change, e.min, e.median, e.max, e.fewest_bounces);
}

// CSV: index,label,min,median,max,abs_max (one row per ensemble) and the per-phase table.
void write_energy_ensembles(std::FILE* summary, std::FILE* phases, const std::vector<EnergyEnsemble>& e);

// Figures energy_e1_<integrator>_<collisions>_<response>_{min,median,max}.
void add_energy_ensemble_figures(StudySummary& s, const std::vector<EnergyEnsemble>& e);

std::string energy_ensemble_finding(const StudySummary& s);

}  // namespace eulerlab
