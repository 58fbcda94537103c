// Time and speed scales of quadratic drag, shared by the drag-limited substeps and the
// diagnosis of an unstable run.
//
// Drag k|q|q/m on the velocity q relative to the air, linearised about |q|, decays a
// perturbation along the motion at the rate 2k|q|/m; explicit stages are stable while
// dt·2k|q|/m < 2, i.e. dt < m/(k|q|). Under constant forces F (weight, the book's wind)
// the relative speed tends to v_eq = sqrt(|F|/k), where the limit becomes m/(k v_eq)
// (= vt/g for gravity alone, vt the terminal speed).
#pragma once

#include <cstddef>

#include "sim/plan.h"

namespace eulerlab {

template <class T>
struct AeroDrag {
    bool present = false;       // still-air drag or relative wind
    double half_rho = 0.0;      // kg/m³
    double cd = 0.0;
    double wx = 0.0, wy = 0.0;  // m/s: air velocity (relative wind), else 0
};

template <class T>
AeroDrag<T> aero_drag(const Plan<T>& plan);

// k = ½ρACd of particle i (kg/m).
template <class T>
double drag_constant_of(const Plan<T>& plan, const AeroDrag<T>& air, std::size_t i);

// Relative speed at which drag balances the constant forces on particle i (m/s).
template <class T>
double equilibrium_speed(const Plan<T>& plan, const AeroDrag<T>& air, std::size_t i);

extern template AeroDrag<float> aero_drag(const Plan<float>&);
extern template AeroDrag<double> aero_drag(const Plan<double>&);
extern template double drag_constant_of(const Plan<float>&, const AeroDrag<float>&, std::size_t);
extern template double drag_constant_of(const Plan<double>&, const AeroDrag<double>&, std::size_t);
extern template double equilibrium_speed(const Plan<float>&, const AeroDrag<float>&, std::size_t);
extern template double equilibrium_speed(const Plan<double>&, const AeroDrag<double>&, std::size_t);

}  // namespace eulerlab
