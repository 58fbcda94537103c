// Dense output between the steps of a one-step solver that has none of its own (GSL's
// rk8pd): Hermite interpolation of the state from the values and derivatives the steps
// already produced, so that no right-hand side is evaluated for a sample.
//
// Two interpolants on a step [ta, tb]:
//  - the cubic through (ya, fa) and (yb, fb): error h^4 y''''(xi) s²(1-s)²/24;
//  - the quintic through those and (yp, fp) at the previous step's start tp < ta (a
//    Hermite stencil over two steps of one smooth segment): error
//    y^(6)(xi) (t-tp)²(t-ta)²(t-tb)²/720, h² times smaller for smooth solutions;
//  - the degree-7 one through those and the step before (three steps), h² smaller again.
// The difference of the last two estimates the quintic's error, which is what the
// caller returns (gsl_backend.cpp: a sample is interpolated only when the difference is
// half the step tolerance or less, else it is integrated).
#pragma once

#include <array>

namespace eulerlab {

using State4 = std::array<double, 4>;

// A solution point: time, state and its derivative f(t, y).
struct HermitePoint {
    double t = 0.0;
    State4 y{}, f{};
};

// The cubic Hermite through a and b, at t.
inline State4 hermite_cubic(const HermitePoint& a, const HermitePoint& b, double t) {
    const double h = b.t - a.t, s = (t - a.t) / h, r = 1.0 - s;
    const double h00 = (1.0 + 2.0 * s) * r * r, h10 = s * r * r, h01 = s * s * (3.0 - 2.0 * s), h11 = -s * s * r;
    State4 out{};
    for (int c = 0; c < 4; ++c) out[c] = h00 * a.y[c] + h10 * h * a.f[c] + h01 * b.y[c] + h11 * h * b.f[c];
    return out;
}

// The Hermite interpolant through n points (values and derivatives at n distinct
// times, n <= 4: degree 2n - 1), at t, in Newton form over the doubled nodes: the divided
// difference over a repeated node is the derivative given there.
inline State4 hermite_through(const HermitePoint* const* pts, int n, double t) {
    double z[8];
    for (int k = 0; k < 2 * n; ++k) z[k] = pts[k / 2]->t;
    State4 out{};
    for (int c = 0; c < 4; ++c) {
        // d[i] holds the divided difference over z[i-j..i] after pass j.
        double d[8], coef[8];
        for (int k = 0; k < 2 * n; ++k) d[k] = pts[k / 2]->y[c];
        coef[0] = d[0];
        for (int j = 1; j < 2 * n; ++j) {
            for (int i = 2 * n - 1; i >= j; --i) {
                if (j == 1 && i % 2 == 1) d[i] = pts[i / 2]->f[c];
                else d[i] = (d[i] - d[i - 1]) / (z[i] - z[i - j]);
            }
            coef[j] = d[j];
        }
        double v = coef[2 * n - 1];  // Horner on the Newton basis
        for (int k = 2 * n - 2; k >= 0; --k) v = v * (t - z[k]) + coef[k];
        out[c] = v;
    }
    return out;
}

// The quintic through p, a and b (p before a: two steps of one smooth segment).
inline State4 hermite_quintic(const HermitePoint& p, const HermitePoint& a, const HermitePoint& b, double t) {
    const HermitePoint* pts[3] = {&p, &a, &b};
    return hermite_through(pts, 3, t);
}

// The degree-7 interpolant through q, p, a and b (three steps of one smooth segment).
inline State4 hermite_septic(const HermitePoint& q, const HermitePoint& p, const HermitePoint& a,
                             const HermitePoint& b, double t) {
    const HermitePoint* pts[4] = {&q, &p, &a, &b};
    return hermite_through(pts, 4, t);
}

}  // namespace eulerlab
