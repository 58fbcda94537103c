// CVODE backend: Adams-Moulton (orders 1-12) with fixed-point iteration, the natural
// choice for this non-stiff problem (no Jacobian), or BDF with Newton iteration and a
// dense 4x4 linear solver (difference-quotient Jacobian), selectable for comparison.
// Rootfinding is CVODE's own (CVodeRootInit, CVodeSetRootDirection).
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>

#include "reference/backend.h"
#include "reference/merged_roots.h"
#include "reference/serial_ops.h"
#include "reference/sundials_common.h"

namespace eulerlab {

namespace {

using sundials::check_pointer;
using sundials::check_setup;

class CvodeBackend final : public Backend {
public:
    CvodeBackend(const BackendConfig& c, bool bdf) : bdf_(bdf), roots_found_(merged_root_count(c.boundary_count, c.shells), 0), flags_(c.root_count, 0) {
        y_ = N_VNew_Serial(4, ctx_.ctx);
        check_pointer(y_, "N_VNew_Serial");
        sundials::install_serial_ops(y_);  // before CVodeInit: the solver's vectors are clones of y_
        dky_ = N_VNew_Serial(4, ctx_.ctx);
        check_pointer(dky_, "N_VNew_Serial");
        sundials::install_serial_ops(dky_);
        N_VConst(0.0, y_);
        mem_ = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx_.ctx);
        check_pointer(mem_, "CVodeCreate");
        check_setup(CVodeSetErrHandlerFn(mem_, sundials::error_handler, &sink_), "CVodeSetErrHandlerFn");
        check_setup(CVodeInit(mem_, sundials::rhs, 0.0, y_), "CVodeInit");
        check_setup(CVodeSStolerances(mem_, c.rtol, c.atol), "CVodeSStolerances");
        check_setup(CVodeSetMaxNumSteps(mem_, c.max_steps), "CVodeSetMaxNumSteps");
        if (std::isfinite(c.max_step)) check_setup(CVodeSetMaxStep(mem_, c.max_step), "CVodeSetMaxStep");
        check_setup(CVodeRootInit(mem_, static_cast<int>(roots_found_.size()), sundials::roots), "CVodeRootInit");
        std::vector<int> dir = merged_root_directions(c.boundary_count, c.shells);
        check_setup(CVodeSetRootDirection(mem_, dir.data()), "CVodeSetRootDirection");
        // Masked root functions are the constant 1; an active contact's turning function on
        // the ground may be exactly 0 at a segment start. Neither deserves a warning.
        check_setup(CVodeSetNoInactiveRootWarn(mem_), "CVodeSetNoInactiveRootWarn");
        if (bdf) {
            A_ = SUNDenseMatrix(4, 4, ctx_.ctx);
            check_pointer(A_, "SUNDenseMatrix");
            ls_ = SUNLinSol_Dense(y_, A_, ctx_.ctx);
            check_pointer(ls_, "SUNLinSol_Dense");
            check_setup(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver");
        } else {
            nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_.ctx);
            check_pointer(nls_, "SUNNonlinSol_FixedPoint");
            check_setup(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
        }
    }

    ~CvodeBackend() override {
        CVodeFree(&mem_);
        if (nls_) SUNNonlinSolFree(nls_);
        if (ls_) SUNLinSolFree(ls_);
        if (A_) SUNMatDestroy(A_);
        N_VDestroy(y_);
        N_VDestroy(dky_);
    }

    void start(ParticleProblem& p, double t0, const double* y0) override {
        p_ = &p;
        double* y = N_VGetArrayPointer(y_);
        for (int i = 0; i < 4; ++i) y[i] = y0[i];
        check_setup(CVodeSetUserData(mem_, &p), "CVodeSetUserData");
        reinit(t0);
        last_was_root_ = false;
    }

    Advance advance(double tout) override {
        Advance out;
        double t = t_;
        int flag = CVode(mem_, tout, y_, &t, CV_NORMAL);
        if (flag == CV_ILL_INPUT && last_was_root_) {
            // "Root found at and very near t": after a root return CVODE checks whether a
            // function that is exactly zero at the root is still zero a tiny time later, and
            // stops if so. A distance with resolution ulp(|p - c|) ~ 4e-15 m at a slow
            // contact (1e-4 m/s) can be exactly zero at both: not an error of the problem.
            // Restarting at the root (its state is y_) clears CVODE's root history; at a
            // start, a function that is zero is simply inactive until it moves away.
            ++recoveries_;
            t = t_;
            double* y = N_VGetArrayPointer(y_);
            for (int i = 0; i < 4; ++i) y[i] = y_root_[i];
            reinit(t_);
            flag = CVode(mem_, tout, y_, &t, CV_NORMAL);
        }
        if (flag < 0) {
            fail_segment(*p_, t, "CVode failed (" + sundials::cvode_flag_name(flag) + "): " + sink_.last);
        }
        t_ = t;
        last_was_root_ = flag == CV_ROOT_RETURN;
        if (last_was_root_) {
            const double* yr = N_VGetArrayPointer(y_);
            for (int i = 0; i < 4; ++i) y_root_[i] = yr[i];
        }
        out.t = t;
        const double* y = N_VGetArrayPointer(y_);
        for (int i = 0; i < 4; ++i) out.y[i] = y[i];
        if (flag == CV_ROOT_RETURN) {
            out.root = true;
            check_run(CVodeGetRootInfo(mem_, roots_found_.data()), "CVodeGetRootInfo");
            expand_merged_flags(*p_, y, roots_found_, flags_);
            out.flags = flags_;
        }
        return out;
    }

    void state_at(double t, double* y) override {
        check_run(CVodeGetDky(mem_, t, 0, dky_), "CVodeGetDky");
        const double* d = N_VGetArrayPointer(dky_);
        for (int i = 0; i < 4; ++i) y[i] = d[i];
    }

    double step_start() override {
        double tn = 0.0, hu = 0.0;
        check_run(CVodeGetCurrentTime(mem_, &tn), "CVodeGetCurrentTime");
        check_run(CVodeGetLastStep(mem_, &hu), "CVodeGetLastStep");
        return tn - hu;
    }

    void collect(ReferenceStats& s) override {
        harvest();
        s.steps += pending_.steps;
        s.rhs_evals += pending_.rhs;
        s.root_evals += pending_.roots;
        s.reinits += recoveries_;
        pending_ = Counters{};
        recoveries_ = 0;
    }

private:
    struct Counters {
        long steps = 0, rhs = 0, roots = 0;
    };

    // CVodeReInit resets CVODE's counters (steps, f and g evaluations at once; the linear
    // solver's when the first step after it initialises the solver, before any new
    // evaluation): add up what they hold before, and count from zero after.
    void harvest() {
        Counters now;
        read_counters(now);
        pending_.steps += now.steps - base_.steps;
        pending_.rhs += now.rhs - base_.rhs;
        pending_.roots += now.roots - base_.roots;
        base_ = now;
    }

    void reinit(double t0) {
        harvest();
        const int flag = CVodeReInit(mem_, t0, y_);
        if (flag < 0) fail_segment(*p_, t0, "CVodeReInit failed: " + sundials::cvode_flag_name(flag));
        base_ = Counters{};
        t_ = t0;
    }

    void read_counters(Counters& c) {
        check_run(CVodeGetNumSteps(mem_, &c.steps), "CVodeGetNumSteps");
        check_run(CVodeGetNumRhsEvals(mem_, &c.rhs), "CVodeGetNumRhsEvals");
        check_run(CVodeGetNumGEvals(mem_, &c.roots), "CVodeGetNumGEvals");
        if (bdf_) {
            // The difference-quotient Jacobian calls the right-hand side too.
            long nfe_ls = 0;
            check_run(CVodeGetNumLinRhsEvals(mem_, &nfe_ls), "CVodeGetNumLinRhsEvals");
            c.rhs += nfe_ls;
        }
    }

    void check_run(int flag, const char* call) {
        if (flag < 0) {
            if (p_) fail_segment(*p_, t_, std::string(call) + " failed: " + sundials::cvode_flag_name(flag));
            check_setup(flag, call);
        }
    }

    sundials::Context ctx_;  // first member: destroyed last
    sundials::ErrorSink sink_;
    bool bdf_;
    N_Vector y_ = nullptr, dky_ = nullptr;
    void* mem_ = nullptr;
    SUNNonlinearSolver nls_ = nullptr;
    SUNMatrix A_ = nullptr;
    SUNLinearSolver ls_ = nullptr;
    ParticleProblem* p_ = nullptr;
    std::vector<int> roots_found_;  // the merged functions' (merged_roots.h)
    std::vector<int> flags_;        // expanded, per root function
    Counters base_, pending_;
    long recoveries_ = 0;
    bool last_was_root_ = false;
    double y_root_[4] = {0, 0, 0, 0};  // the state at the last root return
    double t_ = 0.0;
};

}  // namespace

std::unique_ptr<Backend> make_cvode_backend(const BackendConfig& c, bool bdf) {
    return std::make_unique<CvodeBackend>(c, bdf);
}

}  // namespace eulerlab
