#include "sim/world.h"

#include "sim/drag_scale.h"

namespace eulerlab {

template <class T>
void StepScratch<T>::resize(std::size_t n) {
    for (std::vector<T>* v : {&fx, &fy, &ix, &iy, &vx0, &vy0, &x0, &y0, &svx, &svy, &ax_sum,
                              &ay_sum, &vx_sum, &vy_sum})
        v->assign(n, T(0));
    hit.assign(n, 0);
}

template <class T>
World<T> make_world(const Plan<T>& plan, bool record_events, std::shared_ptr<const ObstacleGrid<T>> grid) {
    World<T> w;
    w.plan = &plan;
    w.state = plan.initial;
    // The previous position starts where the particle starts; in the listing it starts
    // at the origin (the Particle constructor sets it before Initialize places the unit).
    w.px = plan.initial.x;
    w.py = plan.initial.y;
    if (plan.listing) {
        w.px.assign(plan.particle_count(), T(0));
        w.py.assign(plan.particle_count(), T(0));
    }
    w.scratch.resize(plan.particle_count());
    w.forces = build_force_pipeline(plan, true);
    w.explicit_forces = build_force_pipeline(plan, false);
    w.grid = grid ? std::move(grid) : std::make_shared<const ObstacleGrid<T>>(build_obstacle_grid(plan));
    if (!w.grid->empty()) {
        w.near.resize(plan.particle_count());
        w.near_cell.resize(plan.particle_count());
        w.near_entry.resize(plan.particle_count());
        w.near_contact.resize(plan.particle_count());
        w.touching.resize(plan.particle_count());
    }
    w.adaptive_h = static_cast<T>(plan.run.dt);
    const AeroDrag<T> air = aero_drag(plan);
    if (plan.run.integrator == IntegratorKind::substep && air.present) {
        for (std::size_t i = 0; i < plan.particle_count(); ++i) {
            w.drag_rate.push_back(drag_constant_of(plan, air, i) / double(plan.props.mass[i]));
            w.drag_speed_floor.push_back(equilibrium_speed(plan, air, i));
        }
    }
    w.record_events = record_events;
    return w;
}

template struct StepScratch<float>;
template struct StepScratch<double>;
template World<float> make_world(const Plan<float>&, bool, std::shared_ptr<const ObstacleGrid<float>>);
template World<double> make_world(const Plan<double>&, bool, std::shared_ptr<const ObstacleGrid<double>>);

}  // namespace eulerlab
