#include "sim/drag_scale.h"

#include <cmath>

#include "sim/forces.h"

namespace eulerlab {

template <class T>
AeroDrag<T> aero_drag(const Plan<T>& plan) {
    AeroDrag<T> a;
    if (plan.wind && plan.wind->model == WindModel::relative) {
        a.present = true;
        a.half_rho = double(plan.wind->half_rho);
        a.cd = double(plan.wind->cd);
        a.wx = double(plan.wind->speed * plan.wind->dir_x);
        a.wy = double(plan.wind->speed * plan.wind->dir_y);
    } else if (plan.drag) {
        a.present = true;
        a.half_rho = double(plan.drag->half_rho);
        a.cd = double(plan.drag->cd);
    }
    return a;
}

template <class T>
double drag_constant_of(const Plan<T>& plan, const AeroDrag<T>& air, std::size_t i) {
    return drag_constant(air.half_rho, double(plan.props.area[i]), air.cd);
}

template <class T>
double equilibrium_speed(const Plan<T>& plan, const AeroDrag<T>& air, std::size_t i) {
    const double m = double(plan.props.mass[i]);
    double fx = 0.0, fy = 0.0;
    if (plan.gravity) { fx += m * double(plan.gravity->gx); fy += m * double(plan.gravity->gy); }
    if (plan.wind && plan.wind->model == WindModel::book) {
        fx += double(plan.wind->force[i] * plan.wind->dir_x);
        fy += double(plan.wind->force[i] * plan.wind->dir_y);
    }
    const double k = drag_constant_of(plan, air, i);
    return k > 0.0 ? std::sqrt(std::hypot(fx, fy) / k) : INFINITY;
}

template AeroDrag<float> aero_drag(const Plan<float>&);
template AeroDrag<double> aero_drag(const Plan<double>&);
template double drag_constant_of(const Plan<float>&, const AeroDrag<float>&, std::size_t);
template double drag_constant_of(const Plan<double>&, const AeroDrag<double>&, std::size_t);
template double equilibrium_speed(const Plan<float>&, const AeroDrag<float>&, std::size_t);
template double equilibrium_speed(const Plan<double>&, const AeroDrag<double>&, std::size_t);

}  // namespace eulerlab
