#include "sim/first_entry.h"

#include <algorithm>
#include <cmath>

namespace eulerlab {

namespace {

constexpr int kMaxDegree = 4;
constexpr int kBisections = 2000;  // enough to reach adjacent doubles from any bracket in [0, 1e300]

// poly_eval for a degree known at compile time: the same products and sums in the same
// order, unrolled (the bisections below spend most of their time here).
template <int N>
double eval_degree(const double* c, double s) {
    double v = c[N];
    for (int k = N - 1; k >= 0; --k) v = v * s + c[k];
    return v;
}

// Narrows [lo, hi] with gap(lo) > 0 >= gap(hi) (or the reverse, by `rising`) to adjacent
// doubles; returns hi.
template <int N>
double bisect_degree(const double* c, double lo, double hi, bool rising) {
    for (int k = 0; k < kBisections; ++k) {
        const double m = 0.5 * (lo + hi);
        if (!(m > lo && m < hi)) break;
        const bool positive = eval_degree<N>(c, m) > 0.0;
        if (positive != rising) lo = m;
        else hi = m;
    }
    return hi;
}

double bisect(const double* c, int n, double lo, double hi, bool rising) {
    switch (n) {
        case 1: return bisect_degree<1>(c, lo, hi, rising);
        case 2: return bisect_degree<2>(c, lo, hi, rising);
        case 3: return bisect_degree<3>(c, lo, hi, rising);
        case 4: return bisect_degree<4>(c, lo, hi, rising);
        default: break;  // beyond kMaxDegree: not called so
    }
    for (int k = 0; k < kBisections; ++k) {
        const double m = 0.5 * (lo + hi);
        if (!(m > lo && m < hi)) break;
        if ((poly_eval(c, n, m) > 0.0) != rising) lo = m;
        else hi = m;
    }
    return hi;
}

// Whether poly_eval(c, n, s) has one sign, > 0 or <= 0, at every s in [a, b] (a >= 0), shown
// without evaluating it there; then no piece between critical points changes sign and
// no search of the critical points can change what the callers return.
// With S = b >= s >= 0, each term lies between min(c_k, 0) S^k and max(c_k, 0) S^k, so
//   c_0 - N <= P(s) <= c_0 + Q,  N, Q: the sums of |c_k| S^k (k >= 1) over c_k < 0, > 0,
// and Horner's rounding moves the computed value from P(s) by at most
// gamma_2n·A <= 9e-16·A (n <= 4), A = |c_0| + N + Q. N, Q and A are formed here with
// relative errors below 1e-15, so c_0 > N + 1e-9·A (or -c_0 > Q + 1e-9·A) leaves a
// margin of more than 1e-10·A over both: every computed value is > 0 (or < 0). Underflow
// adds at most a few 2^-1074 to any of these sums (b <= 1 keeps every power <= 1), far
// below 1e-10·A for A > 1e-200. A NaN or infinite coefficient fails the comparisons.
bool one_sign(const double* c, int n, double a, double b) {
    if (!(a >= 0.0 && b <= 1.0)) return false;
    double neg = 0.0, pos = 0.0, power = 1.0;
    for (int k = 1; k <= n; ++k) {
        power *= b;
        const double t = c[k] * power;
        if (t < 0.0) neg -= t;
        else pos += t;
    }
    const double all = std::fabs(c[0]) + neg + pos;
    return all > 1e-200 && (c[0] > neg + 1e-9 * all || -c[0] > pos + 1e-9 * all);
}

// Roots of the polynomial strictly inside (a, b), ascending; returns how many.
int roots_inside(const double* c, int n, double a, double b, double* out) {
    while (n > 0 && c[n] == 0.0) --n;
    if (n == 0) return 0;
    // Of one sign on [a, b]: no piece changes sign, so none is found (the linear case
    // below is a closed form, left as it is).
    if (n >= 2 && one_sign(c, n, a, b)) return 0;
    if (n == 1) {
        const double r = -c[0] / c[1];
        if (r > a && r < b) { out[0] = r; return 1; }
        return 0;
    }
    double d[kMaxDegree] = {};
    for (int k = 1; k <= n; ++k) d[k - 1] = double(k) * c[k];
    double crit[kMaxDegree] = {};
    const int nc = roots_inside(d, n - 1, a, b, crit);
    double cuts[kMaxDegree + 2];
    cuts[0] = a;
    std::copy(crit, crit + nc, cuts + 1);
    cuts[nc + 1] = b;
    int found = 0;
    for (int j = 0; j <= nc; ++j) {
        const double l = cuts[j], r = cuts[j + 1];
        const double fl = poly_eval(c, n, l), fr = poly_eval(c, n, r);
        if ((fl > 0.0) != (fr > 0.0)) {
            const double root = bisect(c, n, l, r, fr > 0.0);
            if (root > a && root < b) out[found++] = root;
        }
    }
    return found;
}

}  // namespace

int poly_roots(const double* c, int degree, double a, double b, double* out) {
    return roots_inside(c, degree, a, b, out);
}

double poly_eval(const double* c, int degree, double s) {
    double v = c[degree];
    for (int k = degree - 1; k >= 0; --k) v = v * s + c[k];
    return v;
}

PolyEntry first_entry(const double* c, int degree, double s_max) {
    PolyEntry e;
    int n = degree;
    while (n > 0 && c[n] == 0.0) --n;
    if (n == 0 || !(s_max > 0.0)) return e;
    // Of one sign on [0, s_max]: no piece starts above zero and ends at or below it.
    if (one_sign(c, n, 0.0, s_max)) return e;
    double d[kMaxDegree] = {};
    for (int k = 1; k <= n; ++k) d[k - 1] = double(k) * c[k];
    double crit[kMaxDegree] = {};
    const int nc = roots_inside(d, n - 1, 0.0, s_max, crit);
    double cuts[kMaxDegree + 2];
    cuts[0] = 0.0;
    std::copy(crit, crit + nc, cuts + 1);
    cuts[nc + 1] = s_max;
    for (int j = 0; j <= nc; ++j) {
        const double l = cuts[j], r = cuts[j + 1];
        if (poly_eval(c, n, l) > 0.0 && !(poly_eval(c, n, r) > 0.0)) {
            e.found = true;
            e.piece_start = l;
            e.time = bisect(c, n, l, r, false);
            return e;
        }
    }
    return e;
}

}  // namespace eulerlab
