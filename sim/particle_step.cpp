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
Kinematics<T> heun(const Plan<T>& p, std::size_t i, Kinematics<T> s, T h, const Slide<T>& sl) {
    const T half = h / T(2);
    T ax0, ay0, ax1, ay1;
    accel(p, i, s.vx, s.vy, sl, ax0, ay0);
    const T svx = s.vx + ax0 * h, svy = s.vy + ay0 * h;
    accel(p, i, svx, svy, sl, ax1, ay1);
    s.x = s.x + (s.vx + svx) * half;
    s.y = s.y + (s.vy + svy) * half;
    s.vx = s.vx + (ax0 + ax1) * half;
    s.vy = s.vy + (ay0 + ay1) * half;
    return s;
}

template <class T>
Kinematics<T> rk4(const Plan<T>& p, std::size_t i, Kinematics<T> s, T h, const Slide<T>& sl) {
    const T half = h / T(2), sixth = h / T(6);
    T ax, ay;
    accel(p, i, s.vx, s.vy, sl, ax, ay);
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
Kinematics<T> advance_particle(const Plan<T>& p, std::size_t i, IntegratorKind kind, Kinematics<T> s, T h,
                               const Slide<T>& sl) {
    T ax, ay;
    switch (kind) {
        case IntegratorKind::euler:
            accel(p, i, s.vx, s.vy, sl, ax, ay);
            s.x = s.x + s.vx * h;
            s.y = s.y + s.vy * h;
            s.vx = s.vx + ax * h;
            s.vy = s.vy + ay * h;
            return s;
        case IntegratorKind::book:
        case IntegratorKind::symplectic:
        case IntegratorKind::adaptive:
        case IntegratorKind::substep:
            accel(p, i, s.vx, s.vy, sl, ax, ay);
            s.vx = s.vx + ax * h;
            s.vy = s.vy + ay * h;
            s.x = s.x + s.vx * h;
            s.y = s.y + s.vy * h;
            return s;
        case IntegratorKind::heun: return heun(p, i, s, h, sl);
        case IntegratorKind::rk4: return rk4(p, i, s, h, sl);
        case IntegratorKind::implicit: return implicit_drag(p, i, s, h, sl);
    }
    return s;
}

template <class T>
PositionPolynomial position_polynomial(const Plan<T>& p, std::size_t i, IntegratorKind kind, const Kinematics<T>& s,
                                       const Slide<T>& sl) {
    T ax, ay;
    accel(p, i, s.vx, s.vy, sl, ax, ay);
    PositionPolynomial q;
    double f = 1.0;  // c2 = f a0
    switch (kind) {
        case IntegratorKind::euler: f = 0.0; break;
        case IntegratorKind::heun: f = 0.5; break;
        case IntegratorKind::rk4: f = 0.5; q.exact = !p.has_aero_drag(); break;
        case IntegratorKind::implicit: q.exact = !p.has_aero_drag(); break;
        default: break;
    }
    q.c2x = f * double(ax);
    q.c2y = f * double(ay);
    return q;
}

template Kinematics<float> advance_particle(const Plan<float>&, std::size_t, IntegratorKind, Kinematics<float>, float,
                                            const Slide<float>&);
template Kinematics<double> advance_particle(const Plan<double>&, std::size_t, IntegratorKind, Kinematics<double>,
                                             double, const Slide<double>&);
template PositionPolynomial position_polynomial(const Plan<float>&, std::size_t, IntegratorKind,
                                                const Kinematics<float>&, const Slide<float>&);
template PositionPolynomial position_polynomial(const Plan<double>&, std::size_t, IntegratorKind,
                                                const Kinematics<double>&, const Slide<double>&);

}  // namespace eulerlab
