// Closed forms the tunnelling and restitution studies compare the simulator with.
// Pure functions, no simulator state, so that each derivation is tested on its own
// (tests/test_study_geometry.cpp).
#pragma once

#include <algorithm>
#include <cmath>

namespace eulerlab::geometry {

// ---------------------------------------------------------------------------------------
// Tunnelling of the discrete contact test (studies/tunnelling.cpp).
//
// A particle of radius r moves on the straight line y = cy + b at speed v past a disc of
// radius R at c. The discrete test looks at the positions at the START of each step,
// which lie L = v·dt apart, and responds when the separation s = |p - c| - (R + r) is
// <= tol AND the particle approaches, v·n < 0 with n = (p - c)/|p - c|.
//   * s <= tol holds on the chord of the widened disc of radius Rt = R + r + tol, of
//     length 2 h with h = sqrt(Rt² - b²) (h = 0 when b >= Rt).
//   * For motion along +x, v·n = v (x - cx)/|p - c| < 0 exactly when x < cx: only the
//     FIRST half of the chord, of length h, before the point of closest approach, counts.
//     A sample in the second half overlaps but recedes and gets no response.
//   * With a uniformly random phase of the first sample, the samples form a lattice of
//     spacing L with a uniform offset, so the chance that one of them falls in an
//     interval of length h is min(1, h/L) (exactly one lattice point per length L).
// Hence P(detect) = min(1, h/L) and, for a particle whose line meets the disc itself
// (b < R + r), P(tunnel) = 1 - min(1, h/L). Head-on (b = 0) it tunnels from L > Rt on,
// i.e. from the step ratio v·dt/(2R) = (R + r + tol)/(2R).

// Half the chord of a disc of radius reach cut by a line at distance b from its centre.
inline double half_chord(double b, double reach) {
    const double q = reach * reach - b * b;
    return q > 0.0 ? std::sqrt(q) : 0.0;
}

// Probability that the discrete test responds, for impact parameter b, widened radius
// reach_tol = R + r + tol and sample spacing step_length = v·dt.
inline double discrete_detect_probability(double b, double reach_tol, double step_length) {
    return std::min(1.0, half_chord(b, reach_tol) / step_length);
}

// Probability that a particle whose path meets the disc of radius reach = R + r passes it
// without a response; 0 for a path that misses (b >= reach: nothing to tunnel through).
inline double discrete_tunnel_probability(double b, double reach, double reach_tol, double step_length) {
    if (!(b < reach)) return 0.0;
    return 1.0 - discrete_detect_probability(b, reach_tol, step_length);
}

// Antiderivative of sqrt(a² - b²) in b on [0, a].
inline double half_chord_integral(double b, double a) {
    const double q = std::clamp(b / a, -1.0, 1.0);
    return 0.5 * (b * half_chord(b, a) + a * a * std::asin(q));
}

// Tunnel fraction of a beam of particles with b uniform in [0, reach): the average of
// 1 - min(1, h(b)/L). min(1, h/L) = 1 for b <= b* = sqrt(Rt² - L²) (when L < Rt), and
// h/L beyond, so P(detect) = [b* + (H(reach) - H(b*))/L] / reach with H the
// antiderivative of h (requires reach <= reach_tol, i.e. tol >= 0).
inline double beam_tunnel_fraction(double reach, double reach_tol, double step_length) {
    const double b_star = std::min(reach, half_chord(step_length, reach_tol));
    const double detect =
        (b_star + (half_chord_integral(reach, reach_tol) - half_chord_integral(b_star, reach_tol)) / step_length) /
        reach;
    return std::clamp(1.0 - detect, 0.0, 1.0);
}

// The step length L at which the beam's tunnel fraction reaches `share` (0 < share < 1):
// the fraction grows monotonically with L, from 0 at L = 0 (grazing paths, whose
// half-chord is shorter than any L, tunnel first) towards 1, so bisection on L finds it. With tol = 0 and rho = L/(R + r) the fraction
// is the integral of max(0, 1 - sqrt(1 - beta²)/rho) over beta in [0, 1]: 1 - pi/4 at
// rho = 1, and 1 % at rho = 0.24.
inline double step_length_for_beam_fraction(double reach, double reach_tol, double share) {
    double lo = 0.0, hi = reach_tol;
    while (beam_tunnel_fraction(reach, reach_tol, hi) < share) hi *= 2.0;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (beam_tunnel_fraction(reach, reach_tol, mid) < share ? lo : hi) = mid;
    }
    return lo;
}

// Step ratio v·dt/(2R) above which a head-on particle can tunnel: L > R + r + tol.
inline double head_on_onset_ratio(double R, double r, double tol) { return (R + r + tol) / (2.0 * R); }

// ---------------------------------------------------------------------------------------
// Bouncing under gravity with semi-implicit Euler (studies/restitution.cpp).
//
// The energy the scheme conserves. With g the (signed) gravity vector, a free-flight step
// is v' = v + g h, p' = p + v' h. Then
//   ½|v'|² - ½|v|² = ½ (v' - v)·(v' + v) = ½ h g·(v + v'),
//   -g·(p' - p)   = -h g·v',
//   ½ h g·(v' - v) = ½ h² |g|²,
// and the sum of the three is ½ h g·(v - v') + ½ h² |g|² = -½ h²|g|² + ½ h²|g|² = 0. So
//   E* = ½ m|v|² - m g·p + ½ h m (v·g)  =  KE + PE + ½·dt·m·(v·g)
// is exactly constant in free flight. For g = (0, -9.8): E* = KE + m·9.8·y - ½ dt m 9.8 vy,
// i.e. the plain energy minus ½ dt m |g| vy: a falling particle (vy < 0) has E* > KE + PE.
inline double modified_energy(double m, double y_above, double vx, double vy, double gy, double dt) {
    const double ke = 0.5 * m * (vx * vx + vy * vy);
    const double pe = -m * gy * y_above;
    return ke + pe + 0.5 * dt * m * (vy * gy);
}

inline double plain_energy(double m, double y_above, double vx, double vy, double gy) {
    return 0.5 * m * (vx * vx + vy * vy) - m * gy * y_above;
}

// The samples of a free flight lie on one parabola: from (y, vy) the positions k steps
// on are y + k vy h + gy h² k(k+1)/2 = y + (vy + gy h/2) τ + gy τ²/2 with τ = k h. Its
// vertical speed where it crosses height y_line, squared, is
//   u² = (vy + gy h/2)² + 2 gy (y_line - y),
// and its apex is u²/(2|gy|) above y_line. This is E* again: u² = 2 (E*/m - |gy| y_line)
// + (gy h)²/4 with heights measured from y_line, so heights and speeds defined this way
// are the ones the scheme keeps between contacts.
inline double arc_line_speed_squared(double y, double vy, double y_line, double gy, double dt) {
    const double w = vy + 0.5 * gy * dt;
    return w * w + 2.0 * gy * (y_line - y);
}

inline double arc_apex_height(double y, double vy, double y_line, double gy, double dt) {
    return std::max(0.0, arc_line_speed_squared(y, vy, y_line, gy, dt)) / (2.0 * std::fabs(gy));
}

// Height above y_line of the highest point of a free flight, given a sample (y, vy) of
// it and how long before that sample the flight began (flight_age >= 0; after a contact
// that is 0 for the force response, whose contact step is not free flight, and dt for the
// impulse response, whose flight starts at the snapped point right after the jump). On
// the parabola Y(τ) = y + w τ + gy τ²/2, w = vy + gy dt/2, the apex is at τ* = w/|gy|:
// if τ* >= -flight_age the apex belongs to the flight, else the flight only descends and
// its highest point is its start. Never negative: a flight below the line has height 0.
inline double rebound_height(double y, double vy, double y_line, double gy, double dt, double flight_age) {
    const double w = vy + 0.5 * gy * dt;
    const double apex_time = w / std::fabs(gy);
    if (apex_time >= -flight_age) return arc_apex_height(y, vy, y_line, gy, dt);
    const double tau = -flight_age;
    return std::max(0.0, y + w * tau + 0.5 * gy * tau * tau - y_line);
}

// Start height above the contact line y_line for a drop from rest that crosses the line
// at fraction phase (0, 1) of step K (between samples K-1 and K; the contact is found
// at sample K). From rest the samples fall D_k = |g| h² k(k+1)/2, and the step from K-1
// to K has length |g| h² K, so y0 - y_line = D_{K-1} + phase·|g| h² K.
inline double drop_height_for_phase(int K, double phase, double g_abs, double dt) {
    const double k = static_cast<double>(K);
    return g_abs * dt * dt * (0.5 * k * (k - 1.0) + phase * k);
}

// Ideal bouncing ball dropped from rest at height H (restitution e < 1): first impact at
// t1 = sqrt(2H/g); the n-th flight after it lasts 2 t1 e^n; all end at the Zeno time
// t1 (1 + e)/(1 - e).
inline double zeno_time(double H, double e, double g_abs) {
    return std::sqrt(2.0 * H / g_abs) * (1.0 + e) / (1.0 - e);
}

// Ideal time of the first impact whose rebound speed e^n·v1 is below v_rest (v1 the first
// impact speed), i.e. whose rebound apex e^{2n} H is below v_rest²/(2g): the rest rule
// the study applies to the simulator.
inline double ideal_rest_time(double H, double e, double g_abs, double v_rest) {
    const double t1 = std::sqrt(2.0 * H / g_abs);
    const double v1 = g_abs * t1;
    double t = t1, v_out = e * v1, flight = 2.0 * t1 * e;
    for (int n = 1; n < 100000 && !(v_out < v_rest); ++n) {
        t += flight;
        v_out *= e;
        flight *= e;
    }
    return t;
}

}  // namespace eulerlab::geometry
