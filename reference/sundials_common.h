// Pieces shared by the CVODE and ARKODE backends: the C callbacks (the user data is the
// ParticleProblem), the error handler that keeps SUNDIALS' message for our exception
// instead of printing it, and return-code checking.
#pragma once

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <string>

#include "reference/particle_problem.h"

namespace eulerlab::sundials {

// CVRhsFn / ARKRhsFn. A non-finite value is an unrecoverable failure (-1): retrying with
// a smaller step cannot repair it, and the solver stops instead of shrinking h forever.
int rhs(double t, N_Vector y, N_Vector ydot, void* user_data);
// CVRootFn / ARKRootFn: the merged root functions of merged_roots.h.
int roots(double t, N_Vector y, double* gout, void* user_data);
// The same for a segment in free flight: G and T only (merged_free_flight).
int roots_free_flight(double t, N_Vector y, double* gout, void* user_data);

// Receives SUNDIALS' error and warning messages (CVErrHandlerFn / ARKErrHandlerFn).
struct ErrorSink {
    std::string last;
};
void error_handler(int error_code, const char* module, const char* function, char* msg, void* sink);

// Throws std::runtime_error naming the call when a set-up call fails.
void check_setup(int flag, const char* call);
void check_pointer(const void* p, const char* call);

// The name of a return flag (the SUNDIALS function allocates it; we free it).
std::string cvode_flag_name(int flag);
std::string arkode_flag_name(int flag);

// One SUNContext, N_Vector pair per backend object (never shared between threads).
struct Context {
    SUNContext ctx = nullptr;
    Context();
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
};

}  // namespace eulerlab::sundials
