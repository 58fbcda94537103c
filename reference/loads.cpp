#include "reference/loads.h"

#include "sim/forces.h"

namespace eulerlab {

Force2 net_force(const Plan<double>& plan, std::size_t id, double vx, double vy) {
    const double m = plan.props.mass[id];
    const double area = plan.props.area[id];
    Force2 f;
    if (plan.gravity) {
        f.x += m * plan.gravity->gx;
        f.y += m * plan.gravity->gy;
    }
    const bool relative_wind = plan.wind && plan.wind->model == WindModel::relative;
    if (plan.drag && !relative_wind) {
        double fx, fy;
        drag_force(vx, vy, plan.drag->half_rho, area, plan.drag->cd, fx, fy);
        f.x += fx;
        f.y += fy;
    }
    if (plan.wind) {
        const WindEffect<double>& w = *plan.wind;
        if (relative_wind) {
            // Drag on the velocity relative to the air moving at speed * dir.
            double fx, fy;
            drag_force(vx - w.speed * w.dir_x, vy - w.speed * w.dir_y, w.half_rho, area, w.cd, fx, fy);
            f.x += fx;
            f.y += fy;
        } else {
            f.x += w.force[id] * w.dir_x;
            f.y += w.force[id] * w.dir_y;
        }
    }
    return f;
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
