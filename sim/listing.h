// The published program's own arithmetic (scalar = "listing"). Its state is float, but
// several expressions are not: float #defines (1.23f, 0.6f, 0.1f, -9.8f) meet double
// literals (0.5, 3.14159) and the double _TIMESTEP, so C++ promotes them to double and
// the result is cast back to float. Reproducing those promotions is what makes the
// simulator agree with the program bit for bit; one type throughout (scalar = "float")
// differs from it in the last bits after one step and by metres after a few hundred.
//
// Where the listing's expressions meet the simulator:
//   drag and wind  static_cast<float>(0.5 * rho * V * V * (3.14159 * r * r) * Cd), in
//                  double, left to right, rho and Cd the float constants promoted;
//   impact force   Fi *= J / _TIMESTEP: float J over the double step, cast to float
//                  (one_step_impact_force<true> in sim/forces.h);
//   a * dt, v * dt operator*(Vector, float): the double dt passed as a float (0.1f);
//   Normalize      mymath.h's: a length <= 1e-15f counts as 1, and components below
//                  1e-15f in magnitude are set to 0 afterwards.
#pragma once

#include <cmath>
#include <vector>

namespace eulerlab::listing {

inline constexpr double pi = 3.14159;       // the listing's literal in the area (mymath.h's pi is not used there)
inline constexpr float tolerance = 1e-15f;  // mymath.h's "float type tolerance"

// The constants of a listing plan that the listing holds in double.
struct Constants {
    double half_rho = 0.0;      // 0.5 * (double)rho_f: exact, the expression's first product
    double cd = 0.0;            // (double)Cd_f
    double dt = 0.0;            // _TIMESTEP, the step as the scene writes it (not rounded to float)
    std::vector<double> area;   // per particle: 3.14159 * r * r with r the float radius
};

inline double area(float radius) { return pi * double(radius) * double(radius); }

// 0.5 * rho * V * V * A * Cd evaluated in double left to right, rounded to float once.
inline float aero_magnitude(const Constants& c, float speed, double area) {
    return static_cast<float>(c.half_rho * double(speed) * double(speed) * area * c.cd);
}

// mymath.h's Vector::Normalize on a 2-D vector (its z is 0 and adds +0 to the sum), with
// the length sqrt(x² + y²) already computed by the caller (the same expression, so the
// same float: the listing takes it twice, once as fSpeed or the separation, once here).
inline void normalize(float& x, float& y, float length) {
    const float m = length <= tolerance ? 1.0f : length;
    x /= m;
    y /= m;
    if (std::fabs(x) < tolerance) x = 0.0f;
    if (std::fabs(y) < tolerance) y = 0.0f;
}

// The listing's still-air drag on one particle, Normalize(0 - v) * fDrag, as the two
// functions above form it, written without branches so that a loop over particles
// vectorises (the selects pick one of two computed values; the bits are the same).
inline void drag(const Constants& c, double area, float vx, float vy, float& fx, float& fy) {
    const float speed = std::sqrt(vx * vx + vy * vy);
    const float mag = static_cast<float>(c.half_rho * double(speed) * double(speed) * area * c.cd);
    const float len = speed <= tolerance ? 1.0f : speed;  // |0 - v| is |v|, bit for bit
    float dx = (0.0f - vx) / len, dy = (0.0f - vy) / len;
    dx = std::fabs(dx) < tolerance ? 0.0f : dx;
    dy = std::fabs(dy) < tolerance ? 0.0f : dy;
    fx = dx * mag;
    fy = dy * mag;
}

}  // namespace eulerlab::listing
