#include "reference/serial_ops.h"

#include <cmath>
#include <stdexcept>

namespace eulerlab::sundials {

namespace {

double* data(N_Vector v) { return NV_DATA_S(v); }
sunindextype length(N_Vector v) { return NV_LENGTH_S(v); }

realtype* get_array(N_Vector v) { return NV_DATA_S(v); }

// z[i] = f(i) for every element; the reference's state has 4, unrolled. Element i is read
// before it is written, so z may alias the inputs.
template <class F>
inline void each(double* z, sunindextype n, F f) {
    if (n == 4) {
        z[0] = f(0);
        z[1] = f(1);
        z[2] = f(2);
        z[3] = f(3);
        return;
    }
    for (sunindextype i = 0; i < n; ++i) z[i] = f(i);
}

// z = a x + b y, formed as the library forms it case by case: the cases give the same
// value (multiplying by ±1 is exact) except a = b, a (x + y), and a = -b, a (x - y), and
// they differ in the sign of a zero result (y - x is +0 where -(x - y) is -0), so the
// order of the tests is the library's too.
void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
    const double* xd = data(x);
    const double* yd = data(y);
    double* zd = data(z);
    const sunindextype n = length(z);
    // a = b = 1, CVODE's prediction (most of the calls): every case below gives x + y then
    // (y + x is the same number, signed zeros included), so it can be tested first.
    if (a == 1.0 && b == 1.0) return each(zd, n, [&](sunindextype i) { return xd[i] + yd[i]; });
    const auto axpy = [&](double c, const double* u, const double* v) {  // v + c u
        if (c == 1.0) each(zd, n, [&](sunindextype i) { return v[i] + u[i]; });
        else if (c == -1.0) each(zd, n, [&](sunindextype i) { return v[i] - u[i]; });
        else each(zd, n, [&](sunindextype i) { return v[i] + c * u[i]; });
    };
    if (b == 1.0 && z == y) return axpy(a, xd, yd);
    if (a == 1.0 && z == x) return axpy(b, yd, xd);
    if (a == 1.0 && b == 1.0) return each(zd, n, [&](sunindextype i) { return xd[i] + yd[i]; });
    if (a == 1.0 && b == -1.0) return each(zd, n, [&](sunindextype i) { return xd[i] - yd[i]; });
    if (a == -1.0 && b == 1.0) return each(zd, n, [&](sunindextype i) { return yd[i] - xd[i]; });
    if (a == 1.0) return each(zd, n, [&](sunindextype i) { return b * yd[i] + xd[i]; });
    if (b == 1.0) return each(zd, n, [&](sunindextype i) { return a * xd[i] + yd[i]; });
    if (a == -1.0) return each(zd, n, [&](sunindextype i) { return b * yd[i] - xd[i]; });
    if (b == -1.0) return each(zd, n, [&](sunindextype i) { return a * xd[i] - yd[i]; });
    if (a == b) return each(zd, n, [&](sunindextype i) { return a * (xd[i] + yd[i]); });
    if (a == -b) return each(zd, n, [&](sunindextype i) { return a * (xd[i] - yd[i]); });
    each(zd, n, [&](sunindextype i) { return a * xd[i] + b * yd[i]; });
}

void constant(realtype c, N_Vector z) {
    double* zd = data(z);
    for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = c;
}

void product(N_Vector x, N_Vector y, N_Vector z) {
    const double* xd = data(x);
    const double* yd = data(y);
    double* zd = data(z);
    for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = xd[i] * yd[i];
}

void quotient(N_Vector x, N_Vector y, N_Vector z) {
    const double* xd = data(x);
    const double* yd = data(y);
    double* zd = data(z);
    for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = xd[i] / yd[i];
}

// The library copies for c = 1 and negates for c = -1: the same values as c x.
void scale(realtype c, N_Vector x, N_Vector z) {
    const double* xd = data(x);
    double* zd = data(z);
    each(zd, length(z), [&](sunindextype i) { return c * xd[i]; });
}

void absolute(N_Vector x, N_Vector z) {
    const double* xd = data(x);
    double* zd = data(z);
    for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
    const double* xd = data(x);
    double* zd = data(z);
    for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_constant(N_Vector x, realtype b, N_Vector z) {
    const double* xd = data(x);
    double* zd = data(z);
    for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = xd[i] + b;
}

realtype dot(N_Vector x, N_Vector y) {
    const double* xd = data(x);
    const double* yd = data(y);
    double sum = 0.0;
    for (sunindextype i = 0, n = length(x); i < n; ++i) sum += xd[i] * yd[i];
    return sum;
}

realtype max_norm(N_Vector x) {
    const double* xd = data(x);
    double m = 0.0;
    for (sunindextype i = 0, n = length(x); i < n; ++i)
        if (std::fabs(xd[i]) > m) m = std::fabs(xd[i]);
    return m;
}

realtype weighted_square_sum(N_Vector x, N_Vector w) {
    const double* xd = data(x);
    const double* wd = data(w);
    double sum = 0.0;
    for (sunindextype i = 0, n = length(x); i < n; ++i) {
        const double p = xd[i] * wd[i];
        sum += p * p;
    }
    return sum;
}

// SUNRsqrt: 0 for a sum that is not positive.
realtype wrms_norm(N_Vector x, N_Vector w) {
    const double mean = weighted_square_sum(x, w) / static_cast<double>(length(x));
    return mean <= 0.0 ? 0.0 : std::sqrt(mean);
}

realtype minimum(N_Vector x) {
    const double* xd = data(x);
    double m = xd[0];
    for (sunindextype i = 1, n = length(x); i < n; ++i)
        if (xd[i] < m) m = xd[i];
    return m;
}

// The fused and array operations below are the library's generic fallbacks (used while
// these entries are empty, as they are by default), step for step: the same sequence of
// whole-vector operations, so that aliasing between z and an input behaves the same. The
// two that CVODE calls at every step take linear_sum's case directly.

// z = c0 X0, then z = z + c_i X_i: linear_sum(c_i, X_i, 1, z, z), its a = b = 1 case
// (x + y) or its axpy case (y = z).
int linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z) {
    scale(c[0], X[0], z);
    double* zd = data(z);
    const sunindextype n = length(z);
    for (int i = 1; i < nvec; ++i) {
        const double* xd = data(X[i]);
        const double a = c[i];
        if (a == 1.0) each(zd, n, [&](sunindextype e) { return xd[e] + zd[e]; });
        else if (a == -1.0) each(zd, n, [&](sunindextype e) { return zd[e] - xd[e]; });
        else each(zd, n, [&](sunindextype e) { return zd[e] + a * xd[e]; });
    }
    return 0;
}

// Z_i = a_i x + Y_i: linear_sum(a_i, x, 1, Y_i, Z_i), whose cases give x + y for a = 1,
// y - x for a = -1, else y + a x when Z_i is Y_i (axpy) and a x + y when it is not.
int scale_add_multi(int nvec, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
    const double* xd = data(x);
    for (int i = 0; i < nvec; ++i) {
        const double* yd = data(Y[i]);
        double* zd = data(Z[i]);
        const sunindextype n = length(Z[i]);
        const double c = a[i];
        if (c == 1.0) each(zd, n, [&](sunindextype e) { return xd[e] + yd[e]; });
        else if (c == -1.0) each(zd, n, [&](sunindextype e) { return yd[e] - xd[e]; });
        else if (Z[i] == Y[i]) each(zd, n, [&](sunindextype e) { return yd[e] + c * xd[e]; });
        else each(zd, n, [&](sunindextype e) { return c * xd[e] + yd[e]; });
    }
    return 0;
}

int dot_multi(int nvec, N_Vector x, N_Vector* Y, realtype* out) {
    for (int i = 0; i < nvec; ++i) out[i] = dot(x, Y[i]);
    return 0;
}

int linear_sum_array(int nvec, realtype a, N_Vector* X, realtype b, N_Vector* Y, N_Vector* Z) {
    for (int i = 0; i < nvec; ++i) linear_sum(a, X[i], b, Y[i], Z[i]);
    return 0;
}

int scale_array(int nvec, realtype* c, N_Vector* X, N_Vector* Z) {
    for (int i = 0; i < nvec; ++i) scale(c[i], X[i], Z[i]);
    return 0;
}

int constant_array(int nvec, realtype c, N_Vector* Z) {
    for (int i = 0; i < nvec; ++i) constant(c, Z[i]);
    return 0;
}

int wrms_norm_array(int nvec, N_Vector* X, N_Vector* W, realtype* out) {
    for (int i = 0; i < nvec; ++i) out[i] = wrms_norm(X[i], W[i]);
    return 0;
}

}  // namespace

void install_serial_ops(N_Vector v) {
    if (v == nullptr || N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL)
        throw std::runtime_error("reference solver set-up: install_serial_ops needs a serial N_Vector");
    N_Vector_Ops o = v->ops;
    o->nvgetarraypointer = get_array;
    o->nvlinearsum = linear_sum;
    o->nvconst = constant;
    o->nvprod = product;
    o->nvdiv = quotient;
    o->nvscale = scale;
    o->nvabs = absolute;
    o->nvinv = inverse;
    o->nvaddconst = add_constant;
    o->nvdotprod = dot;
    o->nvmaxnorm = max_norm;
    o->nvwrmsnorm = wrms_norm;
    o->nvmin = minimum;
    o->nvdotprodlocal = dot;
    o->nvmaxnormlocal = max_norm;
    o->nvminlocal = minimum;
    o->nvwsqrsumlocal = weighted_square_sum;
    o->nvlinearcombination = linear_combination;
    o->nvscaleaddmulti = scale_add_multi;
    o->nvdotprodmulti = dot_multi;
    o->nvlinearsumvectorarray = linear_sum_array;
    o->nvscalevectorarray = scale_array;
    o->nvconstvectorarray = constant_array;
    o->nvwrmsnormvectorarray = wrms_norm_array;
}

}  // namespace eulerlab::sundials
