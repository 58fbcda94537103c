// The net force on one particle at velocity (vx, vy), one particle at a time: the same
// terms, in the same order and grouping, as the force stages (sim/force_stages.cpp), so
// that a per-particle step computes the numbers the array stages compute. Used where a
// step is cut per particle (split contacts) and by the reference's right-hand side.
#pragma once

#include <cstddef>

#include "sim/forces.h"
#include "sim/plan.h"

namespace eulerlab {

template <class T>
struct ForceXY {
    T x = T(0), y = T(0);  // N
};

// include_aero = false leaves out still-air drag and relative wind, as the implicit
// integrator's explicit part does.
template <class T>
inline ForceXY<T> particle_force(const Plan<T>& p, std::size_t i, T vx, T vy, bool include_aero = true) {
    ForceXY<T> f;
    const T m = p.props.mass[i], area = p.props.area[i];
    if (p.gravity) {
        f.x = m * p.gravity->gx;
        f.y = m * p.gravity->gy;
    }
    const bool relative_wind = p.wind && p.wind->model == WindModel::relative;
    if (include_aero && p.drag && !relative_wind) {
        T dx, dy;
        drag_force(vx, vy, p.drag->half_rho, area, p.drag->cd, dx, dy);
        f.x += dx;
        f.y += dy;
    }
    if (p.wind && !relative_wind) {
        f.x += p.wind->force[i] * p.wind->dir_x;
        f.y += p.wind->force[i] * p.wind->dir_y;
    }
    if (include_aero && relative_wind) {
        const WindEffect<T>& w = *p.wind;
        T dx, dy;
        drag_force(vx - w.speed * w.dir_x, vy - w.speed * w.dir_y, w.half_rho, area, w.cd, dx, dy);
        f.x += dx;
        f.y += dy;
    }
    return f;
}

}  // namespace eulerlab
