// One integrator step of one particle, for steps that are cut per particle (split
// contacts). The same formulas as the array kernels of sim/integrators.cpp, on one
// particle's state, with an optional sliding constraint: while a particle slides on a
// surface the reaction cancels the part of every force evaluation that pushes into it.
//
// Because forces depend on the velocity only, a step of length s from (x0, v0) is the
// integrator applied with step s, and its position is a function of s alone:
//   euler       x0 + v0 s                        (exact)
//   symplectic  x0 + v0 s + a0 s²                (exact; also book, adaptive, substep)
//   heun        x0 + v0 s + a0 s²/2              (exact: x += (v0 + v0 + a0 s) s/2)
//   rk4         x0 + v0 s + a0 s²/2 + O(s³)      (exact without aerodynamic drag)
//   implicit    x0 + v0 s + a0 s² + O(s³)        (exact without aerodynamic drag)
// with a0 = F(v0)/m. position_polynomial gives these coefficients; where the polynomial
// is not exact, the contact search refines on the step itself.
#pragma once

#include <cstddef>

#include "sim/plan.h"

namespace eulerlab {

template <class T>
struct Kinematics {
    T x, y, vx, vy;
};

template <class T>
struct Slide {
    bool on = false;
    T nx = T(0), ny = T(0);  // outward unit normal of the surface slid on
};

// The acceleration at a state's velocity under a slide (m/s²), with every force.
template <class T>
struct Accel {
    T x = T(0), y = T(0);
};

// What every step from (s, slide) evaluates first (the implicit step excepted: its
// explicit part leaves the aerodynamic forces out), and what position_polynomial needs.
// A contact search steps many times from one sub-step's start: formed there once and
// handed to both, it is the same function of the same values, so the same bits.
template <class T>
Accel<T> start_accel(const Plan<T>& plan, std::size_t i, const Kinematics<T>& s, const Slide<T>& slide);

// One step of length h; a0 = start_accel(plan, i, s, slide).
template <class T>
Kinematics<T> advance_particle(const Plan<T>& plan, std::size_t i, IntegratorKind kind, Kinematics<T> s, T h,
                               const Slide<T>& slide, const Accel<T>& a0);

template <class T>
Kinematics<T> advance_particle(const Plan<T>& plan, std::size_t i, IntegratorKind kind, Kinematics<T> s, T h,
                               const Slide<T>& slide);

// The step's position as x0 + v0 s + c2 s² (per axis); exact says whether that is the
// integrator's position for every s or only its expansion to second order.
struct PositionPolynomial {
    double c2x = 0.0, c2y = 0.0;
    bool exact = true;
};

// From a0 = start_accel(plan, i, s, slide) of the step's start (inline: a few products).
template <class T>
PositionPolynomial position_polynomial(const Plan<T>& plan, IntegratorKind kind, const Accel<T>& a0) {
    PositionPolynomial q;
    double f = 1.0;  // c2 = f a0
    switch (kind) {
        case IntegratorKind::euler: f = 0.0; break;
        case IntegratorKind::heun: f = 0.5; break;
        case IntegratorKind::rk4: f = 0.5; q.exact = !plan.has_aero_drag(); break;
        case IntegratorKind::implicit: q.exact = !plan.has_aero_drag(); break;
        default: break;
    }
    q.c2x = f * double(a0.x);
    q.c2y = f * double(a0.y);
    return q;
}

extern template Accel<float> start_accel(const Plan<float>&, std::size_t, const Kinematics<float>&,
                                         const Slide<float>&);
extern template Accel<double> start_accel(const Plan<double>&, std::size_t, const Kinematics<double>&,
                                          const Slide<double>&);
extern template Kinematics<float> advance_particle(const Plan<float>&, std::size_t, IntegratorKind, Kinematics<float>,
                                                   float, const Slide<float>&, const Accel<float>&);
extern template Kinematics<double> advance_particle(const Plan<double>&, std::size_t, IntegratorKind,
                                                    Kinematics<double>, double, const Slide<double>&,
                                                    const Accel<double>&);
extern template Kinematics<float> advance_particle(const Plan<float>&, std::size_t, IntegratorKind, Kinematics<float>,
                                                   float, const Slide<float>&);
extern template Kinematics<double> advance_particle(const Plan<double>&, std::size_t, IntegratorKind,
                                                    Kinematics<double>, double, const Slide<double>&);

}  // namespace eulerlab
