// Faster operations for SUNDIALS' serial N_Vector, installed in a vector's ops table
// before CVODE or ARKODE clone it (every internal vector of the solver is a clone and
// inherits the table).
//
// Why: Debian's libsundials 6.4.1 is compiled without optimisation (its N_VLinearSum_Serial
// keeps every local on the stack), and for a 4-component state the solver's time is
// mostly such vector calls: 34 % of CVODE Adams on book-text in a profile. These are the
// same operations compiled with the project's flags. Each computes exactly what the
// library's serial vector or the library's generic fallback computes (the same products
// and sums in the same order, including the special cases of N_VLinearSum that round
// differently: c(x + y) for a = b, c(x - y) for a = -b), so solutions are bit-identical.
#pragma once

#include <nvector/nvector_serial.h>

namespace eulerlab::sundials {

// Replaces the hot operations of the serial vector v (throws if v is not serial).
void install_serial_ops(N_Vector v);

}  // namespace eulerlab::sundials
