// ARKODE backend: ERKStep with the Fehlberg 7(8) table (13 stages, order 8 with an
// embedded order-7 error estimate), the order-8 explicit method SUNDIALS 6.4 provides
// (Verner's 8(7) tables arrived in later releases). Dense output for rootfinding and
// sampling is ARKODE's Hermite interpolant of the highest degree it offers (5).
//
// ERKStepReInit does not return ARKODE to its created state: the step-size controller
// keeps its error history and the root-function counter is only reset at the next step.
// So that a particle's result does not depend on the particles integrated before it
// (nor on the thread count), each particle gets a freshly created ERKStep; its segments
// are then re-initialised. Root-function evaluations are counted by our own wrapper.
#include <arkode/arkode_erkstep.h>

#include <cmath>

#include "reference/backend.h"
#include "reference/merged_roots.h"
#include "reference/serial_ops.h"
#include "reference/sundials_common.h"

namespace eulerlab {

namespace {

using sundials::check_pointer;
using sundials::check_setup;

class ArkodeBackend final : public Backend {
public:
    explicit ArkodeBackend(const BackendConfig& c) : c_(c), roots_found_(merged_root_count(c.boundary_count, c.shells), 0), flags_(c.root_count, 0) {
        y_ = N_VNew_Serial(4, ctx_.ctx);
        check_pointer(y_, "N_VNew_Serial");
        sundials::install_serial_ops(y_);  // before ERKStepCreate: the solver's vectors are clones of y_
        dky_ = N_VNew_Serial(4, ctx_.ctx);
        check_pointer(dky_, "N_VNew_Serial");
        sundials::install_serial_ops(dky_);
        N_VConst(0.0, y_);
        create(0.0);
    }

    ~ArkodeBackend() override {
        ERKStepFree(&mem_);
        N_VDestroy(y_);
        N_VDestroy(dky_);
    }

    void start(ParticleProblem& p, double t0, const double* y0) override {
        const bool new_particle = p_ != &p || p.id != id_;
        if (new_particle) harvest();  // the last particle's counts, before the memory goes
        p_ = &p;
        id_ = p.id;
        double* y = N_VGetArrayPointer(y_);
        for (int i = 0; i < 4; ++i) y[i] = y0[i];
        if (new_particle) {
            ERKStepFree(&mem_);
            create(t0);
            root_base_ = p.root_calls;
            t_ = t0;
        } else {
            reinit(t0);
        }
        check_setup(ERKStepSetUserData(mem_, &p), "ERKStepSetUserData");
        last_was_root_ = false;
    }

    Advance advance(double tout) override {
        Advance out;
        double t = t_;
        int flag = ERKStepEvolve(mem_, tout, y_, &t, ARK_NORMAL);
        if (flag == ARK_ILL_INPUT && last_was_root_) {
            // "Root found at and very near t" (ARKODE's rootfinding is CVODE's): a distance
            // exactly zero at the root and a tiny time later. Restart at the root, as the
            // CVODE backend does (see there).
            ++recoveries_;
            t = t_;
            double* y = N_VGetArrayPointer(y_);
            for (int i = 0; i < 4; ++i) y[i] = y_root_[i];
            reinit(t_);
            flag = ERKStepEvolve(mem_, tout, y_, &t, ARK_NORMAL);
        }
        if (flag < 0) {
            fail_segment(*p_, t, "ERKStepEvolve failed (" + sundials::arkode_flag_name(flag) + "): " + sink_.last);
        }
        t_ = t;
        last_was_root_ = flag == ARK_ROOT_RETURN;
        if (last_was_root_) {
            const double* yr = N_VGetArrayPointer(y_);
            for (int i = 0; i < 4; ++i) y_root_[i] = yr[i];
        }
        out.t = t;
        const double* y = N_VGetArrayPointer(y_);
        for (int i = 0; i < 4; ++i) out.y[i] = y[i];
        if (flag == ARK_ROOT_RETURN) {
            out.root = true;
            check_run(ERKStepGetRootInfo(mem_, roots_found_.data()), "ERKStepGetRootInfo");
            expand_merged_flags(*p_, y, roots_found_, flags_);
            out.flags = flags_;
        }
        return out;
    }

    void state_at(double t, double* y) override {
        check_run(ERKStepGetDky(mem_, t, 0, dky_), "ERKStepGetDky");
        const double* d = N_VGetArrayPointer(dky_);
        for (int i = 0; i < 4; ++i) y[i] = d[i];
    }

    double step_start() override {
        double tn = 0.0, hu = 0.0;
        check_run(ERKStepGetCurrentTime(mem_, &tn), "ERKStepGetCurrentTime");
        check_run(ERKStepGetLastStep(mem_, &hu), "ERKStepGetLastStep");
        return tn - hu;
    }

    void collect(ReferenceStats& s) override {
        harvest();
        s.steps += pending_.steps;
        s.rhs_evals += pending_.rhs;
        if (p_) {
            s.root_evals += p_->root_calls - root_base_;
            root_base_ = p_->root_calls;
        }
        s.reinits += recoveries_;
        pending_ = Counters{};
        recoveries_ = 0;
    }

private:
    struct Counters {
        long steps = 0, rhs = 0;
    };

    void configure() {
        check_setup(ERKStepSStolerances(mem_, c_.rtol, c_.atol), "ERKStepSStolerances");
        check_setup(ERKStepSetMaxNumSteps(mem_, c_.max_steps), "ERKStepSetMaxNumSteps");
        if (std::isfinite(c_.max_step)) check_setup(ERKStepSetMaxStep(mem_, c_.max_step), "ERKStepSetMaxStep");
        check_setup(ERKStepRootInit(mem_, static_cast<int>(roots_found_.size()), sundials::roots), "ERKStepRootInit");
        std::vector<int> dir = merged_root_directions(c_.boundary_count, c_.shells);
        check_setup(ERKStepSetRootDirection(mem_, dir.data()), "ERKStepSetRootDirection");
        check_setup(ERKStepSetNoInactiveRootWarn(mem_), "ERKStepSetNoInactiveRootWarn");
    }

    void create(double t0) {
        mem_ = ERKStepCreate(sundials::rhs, t0, y_, ctx_.ctx);
        check_pointer(mem_, "ERKStepCreate");
        check_setup(ERKStepSetErrHandlerFn(mem_, sundials::error_handler, &sink_), "ERKStepSetErrHandlerFn");
        check_setup(ERKStepSetTableNum(mem_, ARKODE_FEHLBERG_13_7_8), "ERKStepSetTableNum");
        check_setup(ERKStepSetInterpolantType(mem_, ARK_INTERP_HERMITE), "ERKStepSetInterpolantType");
        check_setup(ERKStepSetInterpolantDegree(mem_, ARK_INTERP_MAX_DEGREE), "ERKStepSetInterpolantDegree");
        configure();
        base_ = Counters{};
    }

    // ERKStepReInit resets ARKODE's step and right-hand side counters: add up what they
    // hold before, and count from zero after.
    void harvest() {
        if (!mem_) return;
        Counters now;
        read_counters(now);
        pending_.steps += now.steps - base_.steps;
        pending_.rhs += now.rhs - base_.rhs;
        base_ = now;
    }

    void reinit(double t0) {
        harvest();
        const int flag = ERKStepReInit(mem_, sundials::rhs, t0, y_);
        if (flag < 0) fail_segment(*p_, t0, "ERKStepReInit failed: " + sundials::arkode_flag_name(flag));
        base_ = Counters{};
        t_ = t0;
    }

    void read_counters(Counters& c) {
        check_run(ERKStepGetNumSteps(mem_, &c.steps), "ERKStepGetNumSteps");
        check_run(ERKStepGetNumRhsEvals(mem_, &c.rhs), "ERKStepGetNumRhsEvals");
    }

    void check_run(int flag, const char* call) {
        if (flag < 0) {
            if (p_) fail_segment(*p_, t_, std::string(call) + " failed: " + sundials::arkode_flag_name(flag));
            check_setup(flag, call);
        }
    }

    sundials::Context ctx_;
    sundials::ErrorSink sink_;
    BackendConfig c_;
    N_Vector y_ = nullptr, dky_ = nullptr;
    void* mem_ = nullptr;
    ParticleProblem* p_ = nullptr;
    std::vector<int> roots_found_;  // the merged functions' (merged_roots.h)
    std::vector<int> flags_;        // expanded, per root function
    Counters base_, pending_;
    long root_base_ = 0;
    std::size_t id_ = static_cast<std::size_t>(-1);
    long recoveries_ = 0;
    bool last_was_root_ = false;
    double y_root_[4] = {0, 0, 0, 0};  // the state at the last root return
    double t_ = 0.0;
};

}  // namespace

std::unique_ptr<Backend> make_arkode_backend(const BackendConfig& c) {
    return std::make_unique<ArkodeBackend>(c);
}

}  // namespace eulerlab
