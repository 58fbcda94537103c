// Closed-form solutions of the model's simplest cases, to verify the reference solvers
// (DESIGN.md §2). Quadratic drag is F = -k |v| v with k = ½ ρ A Cd (sim/forces.h); g > 0
// is the magnitude of gravity, which points down (-y).
#pragma once

#include <cmath>
#include <cstddef>

namespace eulerlab::closed_form {

// Terminal speed of a fall with quadratic drag: m g = k vt², vt = sqrt(m g / k).
inline double terminal_speed(double m, double g, double k) { return std::sqrt(m * g / k); }

// --- Free fall (no drag): x = x0 + v0 t + ½ a t² per component, a = (0, -g). ----------
inline double free_fall_position(double p0, double v0, double a, double t) { return p0 + v0 * t + 0.5 * a * t * t; }
inline double free_fall_velocity(double v0, double a, double t) { return v0 + a * t; }

// --- Vertical fall from rest with quadratic drag. --------------------------------------
// m dv/dt = -m g + k v² (v <= 0, drag up). With v = -vt u: du/dt = (g/vt)(1 - u²), u(0) = 0,
// so u = tanh(g t / vt) and v = -vt tanh(g t / vt). Integrating, since
// ∫ tanh(a s) ds = ln cosh(a s) / a with a = g / vt:
//   y = y0 - (vt² / g) ln cosh(g t / vt).
inline double drag_fall_velocity(double vt, double g, double t) { return -vt * std::tanh(g * t / vt); }
inline double drag_fall_position(double y0, double vt, double g, double t) {
    // ln cosh(z) = z + log1p(exp(-2z)) - ln 2: no overflow of cosh for large z.
    const double z = g * t / vt;
    return y0 - (vt * vt / g) * (z + std::log1p(std::exp(-2.0 * z)) - std::log(2.0));
}

// --- Thrown upward with quadratic drag: the rise phase, 0 <= t <= t_apex. --------------
// m dv/dt = -m g - k v² (v >= 0, drag down): dv / (1 + v²/vt²) = -g dt, so
// vt atan(v / vt) = vt atan(v0 / vt) - g t:
//   v = vt tan(phi0 - g t / vt),  phi0 = atan(v0 / vt),  apex at t_apex = vt phi0 / g.
// Integrating, since ∫ tan(phi0 - a s) ds = ln(cos(phi0 - a s)) / a with a = g / vt:
//   y = y0 + (vt² / g) ln( cos(phi0 - g t / vt) / cos(phi0) ),
// so the apex height above y0 is (vt² / g) ln(1 / cos phi0) = (vt² / 2g) ln(1 + v0²/vt²).
inline double drag_rise_apex_time(double v0, double vt, double g) { return vt * std::atan(v0 / vt) / g; }
inline double drag_rise_velocity(double v0, double vt, double g, double t) {
    return vt * std::tan(std::atan(v0 / vt) - g * t / vt);
}
inline double drag_rise_position(double y0, double v0, double vt, double g, double t) {
    const double phi0 = std::atan(v0 / vt);
    return y0 + (vt * vt / g) * std::log(std::cos(phi0 - g * t / vt) / std::cos(phi0));
}
inline double drag_rise_apex_height(double v0, double vt, double g) {
    return (vt * vt / (2.0 * g)) * std::log1p((v0 / vt) * (v0 / vt));
}

// --- Horizontal coasting with drag, no gravity (v0 > 0 along +x). ----------------------
// m dv/dt = -k v²: d(1/v)/dt = k/m, so 1/v = 1/v0 + k t / m:
//   v = v0 / (1 + k v0 t / m),  x = x0 + (m / k) ln(1 + k v0 t / m).
inline double coast_velocity(double v0, double k, double m, double t) { return v0 / (1.0 + k * v0 * t / m); }
inline double coast_position(double x0, double v0, double k, double m, double t) {
    return x0 + (m / k) * std::log1p(k * v0 * t / m);
}

// --- Bouncing ball without drag, dropped from rest at height h above the contact height.
// First impact after t1 = sqrt(2 h / g) at speed v1 = g t1. Impact n (n = 1, 2, ...) has
// approach speed e^(n-1) v1 and rebound speed e^n v1; the flight between impacts n and
// n+1 lasts 2 e^n v1 / g, so impact n happens at
//   t_n = t1 + (2 v1 / g) (e + e² + ... + e^(n-1)) = t1 + 2 t1 e (1 - e^(n-1)) / (1 - e),
// and the impacts accumulate (Zeno) at
//   T = t1 + 2 t1 e / (1 - e) = t1 (1 + e) / (1 - e),
// after which the ball rests. The apex after impact n is h e^(2n) above the contact height.
inline double bounce_first_impact_time(double h, double g) { return std::sqrt(2.0 * h / g); }
inline double bounce_first_impact_speed(double h, double g) { return std::sqrt(2.0 * g * h); }
inline double bounce_impact_time(double h, double g, double e, int n) {
    const double t1 = bounce_first_impact_time(h, g);
    return t1 + 2.0 * t1 * e * (1.0 - std::pow(e, n - 1)) / (1.0 - e);
}
inline double bounce_approach_speed(double h, double g, double e, int n) {
    return std::pow(e, n - 1) * bounce_first_impact_speed(h, g);
}
inline double bounce_rebound_speed(double h, double g, double e, int n) {
    return std::pow(e, n) * bounce_first_impact_speed(h, g);
}
inline double bounce_apex_height(double h, double e, int n) { return h * std::pow(e, 2 * n); }
inline double zeno_time(double h, double g, double e) {
    return bounce_first_impact_time(h, g) * (1.0 + e) / (1.0 - e);
}
// Height above the contact at time t (any t >= 0; 0 after the Zeno time).
inline double bounce_height(double h, double g, double e, double t) {
    const double t1 = bounce_first_impact_time(h, g);
    if (t <= t1) return h - 0.5 * g * t * t;
    if (t >= zeno_time(h, g, e)) return 0.0;
    double tn = t1, u = e * g * t1;  // time and rebound speed of the last impact
    for (int n = 1; n < 100000; ++n) {
        const double flight = 2.0 * u / g;
        if (t < tn + flight) break;
        tn += flight;
        u *= e;
    }
    const double s = t - tn;
    return u * s - 0.5 * g * s * s;
}

}  // namespace eulerlab::closed_form
