#include "sim/particle_step.h"

#include <cmath>

#include "sim/forces.h"
#include "sim/particle_force.h"

namespace eulerlab {

namespace {

// Acceleration at velocity (vx, vy); a sliding particle keeps only the part of the force
// that does not push into its surface (the reaction takes the rest).
template <class T>
void accel(const Plan<T>& p, std::size_t i, T vx, T vy, const Slide<T>& sl, T& ax, T& ay, bool aero = true) {
    ForceXY<T> f = particle_force(p, i, vx, vy, aero);
    if (sl.on) {
        const T fn = f.x * sl.nx + f.y * sl.ny;
        if (fn < T(0)) {
            f.x -= fn * sl.nx;
            f.y -= fn * sl.ny;
        }
    }
    const T m = p.props.mass[i];
    ax = f.x / m;
    ay = f.y / m;
}

template <class T>
Kinematics<T> heun(const Plan<T>& p, std::size_t i, Kinematics<T> s, T h, const Slide<T>& sl, const Accel<T>& a0) {
    const T half = h / T(2);
    const T ax0 = a0.x, ay0 = a0.y;
    T ax1, ay1;
    const T svx = s.vx + ax0 * h, svy = s.vy + ay0 * h;
    accel(p, i, svx, svy, sl, ax1, ay1);
    s.x = s.x + (s.vx + svx) * half;
    s.y = s.y + (s.vy + svy) * half;
    s.vx = s.vx + (ax0 + ax1) * half;
    s.vy = s.vy + (ay0 + ay1) * half;
    return s;
}

template <class T>
Kinematics<T> rk4(const Plan<T>& p, std::size_t i, Kinematics<T> s, T h, const Slide<T>& sl, const Accel<T>& a0) {
    const T half = h / T(2), sixth = h / T(6);
    T ax = a0.x, ay = a0.y;
    T ax_sum = ax, ay_sum = ay, vx_sum = s.vx, vy_sum = s.vy;
    T svx = s.vx + ax * half, svy = s.vy + ay * half;
    for (int stage = 2; stage <= 3; ++stage) {
        accel(p, i, svx, svy, sl, ax, ay);
        const T step = stage == 2 ? half : h;
        ax_sum += T(2) * ax;
        ay_sum += T(2) * ay;
        vx_sum += T(2) * svx;
        vy_sum += T(2) * svy;
        svx = s.vx + ax * step;
        svy = s.vy + ay * step;
    }
    accel(p, i, svx, svy, sl, ax, ay);
    ax_sum += ax;
    ay_sum += ay;
    vx_sum += svx;
    vy_sum += svy;
    s.x = s.x + vx_sum * sixth;
    s.y = s.y + vy_sum * sixth;
    s.vx = s.vx + ax_sum * sixth;
    s.vy = s.vy + ay_sum * sixth;
    return s;
}

// The closed-form implicit drag update of sim/integrators.cpp (derivation there).
template <class T>
Kinematics<T> implicit_drag(const Plan<T>& p, std::size_t i, Kinematics<T> s, T h, const Slide<T>& sl) {
    T ax, ay;
    accel(p, i, s.vx, s.vy, sl, ax, ay, false);
    T vx = s.vx + ax * h, vy = s.vy + ay * h;
    if (p.has_aero_drag()) {
        const bool relative = p.wind && p.wind->model == WindModel::relative;
        const T half_rho = relative ? p.wind->half_rho : p.drag->half_rho;
        const T cd = relative ? p.wind->cd : p.drag->cd;
        const T wx = relative ? p.wind->speed * p.wind->dir_x : T(0);
        const T wy = relative ? p.wind->speed * p.wind->dir_y : T(0);
        const T qx = vx - wx, qy = vy - wy;
        const T q = std::sqrt(qx * qx + qy * qy);
        const T c = h * drag_constant(half_rho, p.props.area[i], cd) / p.props.mass[i];
        const T speed = T(2) * q / (T(1) + std::sqrt(T(1) + T(4) * c * q));
        const T factor = T(1) / (T(1) + c * speed);
        vx = wx + qx * factor;
        vy = wy + qy * factor;
    }
    s.vx = vx;
    s.vy = vy;
    s.x = s.x + vx * h;
    s.y = s.y + vy * h;
    return s;
}

}  // namespace

template <class T>
Accel<T> start_accel(const Plan<T>& p, std::size_t i, const Kinematics<T>& s, const Slide<T>& sl) {
    Accel<T> a;
    accel(p, i, s.vx, s.vy, sl, a.x, a.y);
    return a;
}

template <class T>
Kinematics<T> advance_particle(const Plan<T>& p, std::size_t i, IntegratorKind kind, Kinematics<T> s, T h,
                               const Slide<T>& sl, const Accel<T>& a0) {
    const T ax = a0.x, ay = a0.y;
    switch (kind) {
        case IntegratorKind::euler:
            s.x = s.x + s.vx * h;
            s.y = s.y + s.vy * h;
            s.vx = s.vx + ax * h;
            s.vy = s.vy + ay * h;
            return s;
        case IntegratorKind::book:
        case IntegratorKind::symplectic:
        case IntegratorKind::adaptive:
        case IntegratorKind::substep:
            s.vx = s.vx + ax * h;
            s.vy = s.vy + ay * h;
            s.x = s.x + s.vx * h;
            s.y = s.y + s.vy * h;
            return s;
        case IntegratorKind::heun: return heun(p, i, s, h, sl, a0);
        case IntegratorKind::rk4: return rk4(p, i, s, h, sl, a0);
        case IntegratorKind::implicit: return implicit_drag(p, i, s, h, sl);  // its own first evaluation
    }
    return s;
}

template <class T>
Kinematics<T> advance_particle(const Plan<T>& p, std::size_t i, IntegratorKind kind, Kinematics<T> s, T h,
                               const Slide<T>& sl) {
    // The implicit step evaluates its own (a0 unused).
    return advance_particle(p, i, kind, s, h, sl, kind == IntegratorKind::implicit ? Accel<T>{} : start_accel(p, i, s, sl));
}

template Accel<float> start_accel(const Plan<float>&, std::size_t, const Kinematics<float>&, const Slide<float>&);
template Accel<double> start_accel(const Plan<double>&, std::size_t, const Kinematics<double>&, const Slide<double>&);
template Kinematics<float> advance_particle(const Plan<float>&, std::size_t, IntegratorKind, Kinematics<float>, float,
                                            const Slide<float>&, const Accel<float>&);
template Kinematics<double> advance_particle(const Plan<double>&, std::size_t, IntegratorKind, Kinematics<double>,
                                             double, const Slide<double>&, const Accel<double>&);
template Kinematics<float> advance_particle(const Plan<float>&, std::size_t, IntegratorKind, Kinematics<float>, float,
                                            const Slide<float>&);
template Kinematics<double> advance_particle(const Plan<double>&, std::size_t, IntegratorKind, Kinematics<double>,
                                             double, const Slide<double>&);

}  // namespace eulerlab
