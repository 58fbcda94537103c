// Faster operations for SUNDIALS' serial N_Vector, installed in a vector's ops table
// before CVODE or ARKODE clone it (every internal vector of the solver is a clone and
// inherits the table).
//
// Why: Debian's libsundials 6.4.1 is compiled without optimisation (its N_VLinearSum_Serial
// keeps every local on the stack), and for a 4-component state the solver's time is
// mostly such vector calls: 34 % of CVODE Adams on book-text in a profile. These are the
// same operations compiled with the project's flags. Each computes exactly what the
// library's serial vector or the library's generic fallback computes: the same products
// and sums in the same order, N_VLinearSum through the library's own sequence of special
// cases (which round differently for a = b and a = -b, and differ in the sign of a zero
// result elsewhere), and the fused operations as the fallbacks' sequence of whole-vector
// operations. Solutions are therefore bit-identical (tests/test_reference_internals.cpp).
#pragma once

#include <nvector/nvector_serial.h>

namespace eulerlab::sundials {

// Replaces the hot operations of the serial vector v (throws if v is not serial).
void install_serial_ops(N_Vector v);

}  // namespace eulerlab::sundials
