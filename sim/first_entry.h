// The earliest time at which a gap given as a polynomial in time becomes <= 0 from > 0:
// the contact time of a step whose position is a polynomial in the sub-step length
// (sim/particle_step.h). Degree <= 4 (a quadratic path against a circle).
//
// Method: the roots of the derivative (found the same way, recursively) cut [0, s_max]
// into pieces on which the polynomial is monotone; the first piece that starts above
// zero and ends at or below it holds the entry, which bisection narrows to adjacent
// doubles. Nothing divides by a leading coefficient, so a nearly degenerate polynomial
// (a path that is almost straight) needs no special case.
#pragma once

namespace eulerlab {

struct PolyEntry {
    bool found = false;
    double piece_start = 0.0;  // start of the monotone piece holding the entry (gap > 0 there)
    double time = 0.0;         // the entry: gap(time) <= 0, gap(previous double) > 0
};

// c[0..degree]: gap(s) = c[0] + c[1] s + ... + c[degree] s^degree, degree <= 4.
PolyEntry first_entry(const double* c, int degree, double s_max);

double poly_eval(const double* c, int degree, double s);

// The sign changes of the polynomial strictly inside (a, b), ascending, each to adjacent
// doubles; returns how many (at most degree).
int poly_roots(const double* c, int degree, double a, double b, double* out);

}  // namespace eulerlab
