#include "reference/loads.h"

#include "sim/forces.h"
#include "sim/particle_force.h"

namespace eulerlab {

Force2 net_force(const Plan<double>& plan, std::size_t id, double vx, double vy) {
    const ForceXY<double> f = particle_force(plan, id, vx, vy);
    return {f.x, f.y};
}

Force2 constant_force(const Plan<double>& plan, std::size_t id) {
    Force2 f;
    const double m = plan.props.mass[id];
    if (plan.gravity) {
        f.x += m * plan.gravity->gx;
        f.y += m * plan.gravity->gy;
    }
    if (plan.wind && plan.wind->model == WindModel::book) {
        f.x += plan.wind->force[id] * plan.wind->dir_x;
        f.y += plan.wind->force[id] * plan.wind->dir_y;
    }
    return f;
}

double drag_constant_of(const Plan<double>& plan, std::size_t id) {
    const double area = plan.props.area[id];
    if (plan.wind && plan.wind->model == WindModel::relative)
        return drag_constant(plan.wind->half_rho, area, plan.wind->cd);
    if (plan.drag) return drag_constant(plan.drag->half_rho, area, plan.drag->cd);
    return 0.0;
}

}  // namespace eulerlab
