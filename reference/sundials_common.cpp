#include "reference/sundials_common.h"

#include "reference/merged_roots.h"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>

#include <cstdlib>
#include <stdexcept>

namespace eulerlab::sundials {

int rhs(double t, N_Vector y, N_Vector ydot, void* user_data) {
    auto* p = static_cast<ParticleProblem*>(user_data);
    return particle_rhs(*p, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : -1;
}

int roots(double t, N_Vector y, double* gout, void* user_data) {
    auto* p = static_cast<ParticleProblem*>(user_data);
    return particle_roots_merged(*p, t, N_VGetArrayPointer(y), gout) ? 0 : -1;
}

int roots_free_flight(double t, N_Vector y, double* gout, void* user_data) {
    auto* p = static_cast<ParticleProblem*>(user_data);
    return particle_roots_free_flight(*p, t, N_VGetArrayPointer(y), gout) ? 0 : -1;
}

void error_handler(int error_code, const char* module, const char* function, char* msg, void* sink) {
    auto* s = static_cast<ErrorSink*>(sink);
    s->last = std::string(module ? module : "?") + "::" + (function ? function : "?") + " (" +
              std::to_string(error_code) + "): " + (msg ? msg : "");
}

void check_setup(int flag, const char* call) {
    if (flag < 0) throw std::runtime_error(std::string("reference solver set-up: ") + call + " failed (" +
                                           std::to_string(flag) + ")");
}

void check_pointer(const void* p, const char* call) {
    if (p == nullptr) throw std::runtime_error(std::string("reference solver set-up: ") + call + " returned NULL");
}

std::string cvode_flag_name(int flag) {
    char* name = CVodeGetReturnFlagName(flag);
    std::string out = name ? name : std::to_string(flag);
    std::free(name);
    return out;
}

std::string arkode_flag_name(int flag) {
    char* name = ERKStepGetReturnFlagName(flag);
    std::string out = name ? name : std::to_string(flag);
    std::free(name);
    return out;
}

Context::Context() {
    check_setup(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
}

Context::~Context() {
    if (ctx) SUNContext_Free(&ctx);
}

}  // namespace eulerlab::sundials
