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

template <class T>
Kinematics<T> advance_particle(const Plan<T>& plan, std::size_t i, IntegratorKind kind, Kinematics<T> s, T h,
                               const Slide<T>& slide);

// The step's position as x0 + v0 s + c2 s² (per axis); exact says whether that is the
// integrator's position for every s or only its expansion to second order.
struct PositionPolynomial {
    double c2x = 0.0, c2y = 0.0;
    bool exact = true;
};

template <class T>
PositionPolynomial position_polynomial(const Plan<T>& plan, std::size_t i, IntegratorKind kind, const Kinematics<T>& s,
                                       const Slide<T>& slide);

extern template Kinematics<float> advance_particle(const Plan<float>&, std::size_t, IntegratorKind, Kinematics<float>,
                                                   float, const Slide<float>&);
extern template Kinematics<double> advance_particle(const Plan<double>&, std::size_t, IntegratorKind,
                                                    Kinematics<double>, double, const Slide<double>&);
extern template PositionPolynomial position_polynomial(const Plan<float>&, std::size_t, IntegratorKind,
                                                       const Kinematics<float>&, const Slide<float>&);
extern template PositionPolynomial position_polynomial(const Plan<double>&, std::size_t, IntegratorKind,
                                                       const Kinematics<double>&, const Slide<double>&);

}  // namespace eulerlab
