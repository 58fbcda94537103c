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
    CvodeBackend(const BackendConfig& c, bool bdf)
        : bdf_(bdf), roots_found_(merged_root_count(c.boundary_count, c.shells), 0),
          free_found_(kFreeFlightRoots, 0), flags_(c.root_count, 0) {
        y_ = N_VNew_Serial(4, ctx_.ctx);
        check_pointer(y_, "N_VNew_Serial");
        sundials::install_serial_ops(y_);  // before CVodeInit: the solver's vectors are clones of y_
        dky_ = N_VNew_Serial(4, ctx_.ctx);
        check_pointer(dky_, "N_VNew_Serial");
        sundials::install_serial_ops(dky_);
        N_VConst(0.0, y_);
        // Two solvers, the same but for their root functions: every merged function, and
        // G and T alone for segments in free flight (merged_roots.h). A segment starts on
        // the one it needs; both live as long as the backend, so no restart allocates.
        make_solver(full_, c, static_cast<int>(roots_found_.size()), sundials::roots,
                    merged_root_directions(c.boundary_count, c.shells));
        std::vector<int> dir = merged_root_directions(c.boundary_count, c.shells);
        dir.resize(kFreeFlightRoots);
        make_solver(free_, c, static_cast<int>(kFreeFlightRoots), sundials::roots_free_flight, dir);
        cur_ = &full_;
    }

    ~CvodeBackend() override {
        for (Solver* s : {&full_, &free_}) {
            if (s->mem) CVodeFree(&s->mem);
            if (s->nls) SUNNonlinSolFree(s->nls);
            if (s->ls) SUNLinSolFree(s->ls);
            if (s->A) SUNMatDestroy(s->A);
        }
        N_VDestroy(y_);
        N_VDestroy(dky_);
    }

    void start(ParticleProblem& p, double t0, const double* y0) override {
        p_ = &p;
        double* y = N_VGetArrayPointer(y_);
        for (int i = 0; i < 4; ++i) y[i] = y0[i];
        harvest();  // the counters of the solver the last segment ran on
        cur_ = merged_free_flight(p) ? &free_ : &full_;
        base_ = Counters{};
        read_counters(base_);
        check_setup(CVodeSetUserData(cur_->mem, &p), "CVodeSetUserData");
        reinit(t0);
        last_was_root_ = false;
    }

    Advance advance(double tout) override {
        Advance out;
        double t = t_;
        int flag = CVode(cur_->mem, tout, y_, &t, CV_NORMAL);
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
            flag = CVode(cur_->mem, tout, y_, &t, CV_NORMAL);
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
            std::vector<int>& found = cur_ == &free_ ? free_found_ : roots_found_;
            check_run(CVodeGetRootInfo(cur_->mem, found.data()), "CVodeGetRootInfo");
            expand_merged_flags(*p_, y, found, flags_);
            out.flags = flags_;
        }
        return out;
    }

    void state_at(double t, double* y) override {
        check_run(CVodeGetDky(cur_->mem, t, 0, dky_), "CVodeGetDky");
        const double* d = N_VGetArrayPointer(dky_);
        for (int i = 0; i < 4; ++i) y[i] = d[i];
    }

    double step_start() override {
        double tn = 0.0, hu = 0.0;
        check_run(CVodeGetCurrentTime(cur_->mem, &tn), "CVodeGetCurrentTime");
        check_run(CVodeGetLastStep(cur_->mem, &hu), "CVodeGetLastStep");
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
    struct Solver {
        void* mem = nullptr;
        SUNNonlinearSolver nls = nullptr;
        SUNMatrix A = nullptr;
        SUNLinearSolver ls = nullptr;
    };

    void make_solver(Solver& s, const BackendConfig& c, int root_count, CVRootFn g, std::vector<int> dir) {
        s.mem = CVodeCreate(bdf_ ? CV_BDF : CV_ADAMS, ctx_.ctx);
        check_pointer(s.mem, "CVodeCreate");
        void* mem = s.mem;
        check_setup(CVodeSetErrHandlerFn(mem, sundials::error_handler, &sink_), "CVodeSetErrHandlerFn");
        check_setup(CVodeInit(mem, sundials::rhs, 0.0, y_), "CVodeInit");
        check_setup(CVodeSStolerances(mem, c.rtol, c.atol), "CVodeSStolerances");
        check_setup(CVodeSetMaxNumSteps(mem, c.max_steps), "CVodeSetMaxNumSteps");
        if (std::isfinite(c.max_step)) check_setup(CVodeSetMaxStep(mem, c.max_step), "CVodeSetMaxStep");
        check_setup(CVodeRootInit(mem, root_count, g), "CVodeRootInit");
        check_setup(CVodeSetRootDirection(mem, dir.data()), "CVodeSetRootDirection");
        // Masked root functions are the constant 1; an active contact's turning function on
        // the ground may be exactly 0 at a segment start. Neither deserves a warning.
        check_setup(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
        if (bdf_) {
            s.A = SUNDenseMatrix(4, 4, ctx_.ctx);
            check_pointer(s.A, "SUNDenseMatrix");
            s.ls = SUNLinSol_Dense(y_, s.A, ctx_.ctx);
            check_pointer(s.ls, "SUNLinSol_Dense");
            check_setup(CVodeSetLinearSolver(mem, s.ls, s.A), "CVodeSetLinearSolver");
        } else {
            s.nls = SUNNonlinSol_FixedPoint(y_, 0, ctx_.ctx);
            check_pointer(s.nls, "SUNNonlinSol_FixedPoint");
            check_setup(CVodeSetNonlinearSolver(mem, s.nls), "CVodeSetNonlinearSolver");
        }
    }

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
        const int flag = CVodeReInit(cur_->mem, t0, y_);
        if (flag < 0) fail_segment(*p_, t0, "CVodeReInit failed: " + sundials::cvode_flag_name(flag));
        base_ = Counters{};
        t_ = t0;
    }

    void read_counters(Counters& c) {
        check_run(CVodeGetNumSteps(cur_->mem, &c.steps), "CVodeGetNumSteps");
        check_run(CVodeGetNumRhsEvals(cur_->mem, &c.rhs), "CVodeGetNumRhsEvals");
        check_run(CVodeGetNumGEvals(cur_->mem, &c.roots), "CVodeGetNumGEvals");
        if (bdf_) {
            // The difference-quotient Jacobian calls the right-hand side too.
            long nfe_ls = 0;
            check_run(CVodeGetNumLinRhsEvals(cur_->mem, &nfe_ls), "CVodeGetNumLinRhsEvals");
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
    Solver full_, free_;
    Solver* cur_ = nullptr; // the one the current segment runs on
    ParticleProblem* p_ = nullptr;
    std::vector<int> roots_found_;  // the merged functions' (merged_roots.h)
    std::vector<int> free_found_;   // free_'s two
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
