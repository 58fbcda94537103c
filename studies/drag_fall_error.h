// Leading position error of explicit Euler and of semi-implicit (symplectic, the book's)
// Euler on the vertical fall from rest with quadratic drag, from the closed form
// (reference/closed_forms.h): why explicit Euler is about 2.7x closer on the drag fall.
//
// Both schemes take the same velocity step v += h f(v), f(v) = -g + (k/m) v² (k = ½ρCdA,
// v <= 0 falling). To first order in h that step follows the modified equation
// v' = f - (h/2) f' f, i.e. the exact solution on the stretched clock
// τ(t) = t - (h/2) ∫ f'(v) ds = t - h (k/m) Y(t), Y = y - y0, so the velocity error is
// e_v = -(h k/m) v' Y and, integrating by parts, ∫₀ᵗ e_v = -(h k/m) (v Y - ∫ v²). With
// s = g t / vt (vt the terminal speed), v = -vt tanh s, Y = -(vt²/g) ln cosh s this is
//     ∫₀ᵗ e_v = -h vt G(s),   G(s) = tanh s · ln cosh s - s + tanh s   (G -> 1 - ln 2).
// The position steps differ: explicit Euler adds h v_n (a left Riemann sum of v, short by
// -(h/2)(v(t) - v(0))), semi-implicit Euler h v_{n+1} (a right sum, long by as much). So
//     explicit Euler:       e_y =  h vt (tanh(s)/2 - G(s))   (the two parts cancel in part)
//     semi-implicit Euler:  e_y = -h vt (tanh(s)/2 + G(s))   (they add up)
// and the max position error over the samples is C h with these coefficients.
#pragma once

#include <vector>

namespace eulerlab::drag_fall_error {

struct Coefficients {
    double explicit_euler = 0.0;   // m/s: max |e_y| / h over the samples
    double semi_implicit = 0.0;    // m/s
    double t_explicit = 0.0;       // s: where explicit Euler's error is largest
    double t_semi_implicit = 0.0;  // s
    double ratio() const { return semi_implicit / explicit_euler; }
};

double g_function(double s);

// Over the sample times t (s), for terminal speed vt (m/s) and gravity g (m/s², > 0).
Coefficients leading_coefficients(double vt, double g, const std::vector<double>& times);

}  // namespace eulerlab::drag_fall_error
