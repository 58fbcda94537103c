#include "studies/work_cost.h"

#include <stdexcept>

#include "sim/run.h"

namespace eulerlab {

double evals_per_step(IntegratorKind k) {
    switch (k) {
        case IntegratorKind::heun: return 2.0;
        case IntegratorKind::rk4: return 4.0;
        default: return 1.0;
    }
}

RunWork run_work(IntegratorKind k, CollisionMode m, std::size_t particles, std::size_t surfaces, long long steps,
                 long long substeps) {
    // The substep integrator counts inner steps of the whole world, the adaptive one
    // inner steps of each particle (three per trial: one of h, two of h/2).
    double ps = double(steps) * double(particles);
    if (k == IntegratorKind::substep) ps = double(substeps) * double(particles);
    if (k == IntegratorKind::adaptive) ps = double(substeps);
    return {ps, ps * evals_per_step(k), ps * double(surfaces), k, m};
}

double plan_work_per_particle_second(const Plan<double>& plan, long long steps, long long substeps) {
    const std::size_t n = plan.particle_count();
    const std::size_t surfaces = plan.obstacles.size() + (plan.ground ? 1 : 0);
    const RunWork w = run_work(plan.run.integrator, plan.run.collisions, n, surfaces, steps, substeps);
    return work_units(w) / (double(n) * plan.run.t_end);
}

double fixed_step_work(const Plan<double>& plan) {
    const std::optional<long long> steps = step_count(plan.run.t_end, plan.run.dt);
    if (!steps || plan.run.integrator == IntegratorKind::substep || plan.run.integrator == IntegratorKind::adaptive)
        throw std::logic_error("fixed_step_work: not a fixed-step run of a whole number of steps");
    return plan_work_per_particle_second(plan, *steps, 0);
}

double work_units(const RunWork& w) {
    using namespace cost_model;
    const bool split = w.collisions == CollisionMode::split;
    const double test = w.collisions == CollisionMode::discrete ? discrete_test : split ? split_test : swept_test;
    const double step = particle_step + (w.integrator == IntegratorKind::adaptive ? adaptive_step : 0.0);
    return step * w.particle_steps + (rhs_eval + (split ? split_rhs_eval : 0.0)) * w.rhs_evals + test * w.contact_tests;
}

double work_units(const ReferenceStats& s) {
    return cost_model::reference_step * double(s.steps) + cost_model::reference_rhs * double(s.rhs_evals) +
           cost_model::reference_root * double(s.root_evals);
}

}  // namespace eulerlab
