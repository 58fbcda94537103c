// The force laws of the chapter, written once. The simulator's array stages and the
// reference solver's right-hand side both call these, so that a difference between the
// two is integration error and nothing else (DESIGN.md §2).
//
// The arithmetic follows the book's listing operation by operation, so that the fast
// path and the literal port (sim/book_port.h) agree bit for bit in the same scalar type:
//   fDrag = 0.5 * rho * speed * speed * (pi r²) * Cd     evaluated left to right,
//   vDrag = normalize(-v) * fDrag                        divide first, then scale.
#pragma once

#include <cmath>

namespace eulerlab {

template <class T>
inline constexpr T pi_v = static_cast<T>(3.14159265358979323846);

// Projected area of a sphere of radius r, as the book computes it: (pi * r) * r.
template <class T>
inline T projected_area(T radius) { return pi_v<T> * radius * radius; }

// Magnitude of the quadratic drag law ½ρV²ACd, in the book's left-to-right grouping,
// with half_rho = 0.5 * rho already formed (the book's first product).
template <class T>
inline T drag_magnitude(T half_rho, T speed, T area, T cd) {
    return half_rho * speed * speed * area * cd;
}

// Still-air drag on a particle moving with velocity (vx, vy): -v̂ · ½ρ|v|²ACd.
// A zero velocity gives zero drag: the book's Normalize leaves a zero vector unchanged
// (it divides by 1 when the length is zero), never 0/0.
// In two halves, so that a loop can take the square roots of many particles in one pass
// and the divisions in another (sim/fused_kick.cpp): norm, the divisor of the direction
// (the speed, 1 for a zero one), and mag, the magnitude; then the force from them.
template <class T>
inline void drag_norm_and_magnitude(T vx, T vy, T half_rho, T area, T cd, T& norm, T& mag) {
    const T speed = std::sqrt(vx * vx + vy * vy);
    mag = drag_magnitude(half_rho, speed, area, cd);
    norm = speed > T(0) ? speed : T(1);
}

template <class T>
inline void drag_from_norm(T vx, T vy, T norm, T mag, T& fx, T& fy) {
    fx = (-vx / norm) * mag;
    fy = (-vy / norm) * mag;
}

template <class T>
inline void drag_force(T vx, T vy, T half_rho, T area, T cd, T& fx, T& fy) {
    T norm, mag;
    drag_norm_and_magnitude(vx, vy, half_rho, area, cd, norm, mag);
    drag_from_norm(vx, vy, norm, mag, fx, fy);
}

// The drag constant k of F = k|v|v (N s²/m²), for time scales and stability limits.
template <class T>
inline T drag_constant(T half_rho, T area, T cd) { return half_rho * area * cd; }

// The book's wind: a constant force ½ρW²ACd along the wind direction, whatever the
// particle's velocity. (The physically relative model is drag_force on v - w.)
template <class T>
inline T book_wind_magnitude(T half_rho, T wind_speed, T area, T cd) {
    return half_rho * wind_speed * wind_speed * area * cd;
}

// Impulse magnitude of one contact (chapter 5): J = -(v·n)(e+1) / (1/m + 1/M).
// For the ground the book writes -(v·n)(e+1) m, which is the M = inf case; we keep the
// book's form there (see contacts) so that the rounding matches the listing.
template <class T>
inline T contact_impulse(T vn, T restitution, T inv_mass, T inv_mass_other) {
    return -vn * (restitution + T(1)) / (inv_mass + inv_mass_other);
}

// The book's one-step impact force J/dt. The published program (Listing, float) divides
// its float J by the double _TIMESTEP (h_wide: the step as the scene writes it) and
// rounds the quotient to float; the clean arithmetics divide by the step h in their type.
template <bool Listing, class T>
inline T one_step_impact_force(T impulse, T h, double h_wide) {
    if constexpr (Listing) return static_cast<T>(double(impulse) / h_wide);
    else return impulse / h;
}

}  // namespace eulerlab
