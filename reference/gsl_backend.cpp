// GSL backend: rk8pd (Dormand-Prince 8(7)) stepped with gsl_odeiv2_evolve_apply under the
// standard error control, and this library's own event location, independent of
// SUNDIALS' rootfinding:
//  - after every accepted step [ta, tb], each root function is compared at both ends; a
//    sign change in the function's direction is an event in the step (zero counts as
//    positive: a function that is exactly zero at a segment start, the particle placed on
//    a surface, is found when it first becomes negative);
//  - the event time is located on g(y(t)), to 1e-13 s. A boundary's crossing: Newton's
//    method from a guess on the Hermite position, checked by a bracket one tolerance wide,
//    on y(t) from one probe at the guess (re-integrating from the step start (ta, ya) with
//    one rk8pd step of size t - ta) and short RK4 steps from that probe (near_root_state:
//    19 evaluations for a typical event, where probes alone took 36 to 48). Anything else,
//    or a check that fails, by Brent's method on probes. The earliest root over all
//    functions is reported, past the crossing;
//  - a turning point (root functions [B, 2B)) whose boundary is out of reach over the
//    step is not located at all (see turning_out_of_reach): the driver only checks a
//    boundary at its minimum, and this one cannot be negative there;
//  - after a root the integration goes on from the root with the evolve object reset
//    (its cached derivative belongs to the end of the abandoned step);
//  - a step that starts leaving an obstacle which pulls the particle back is no longer
//    than the time back to its surface (hop_cap), so that no step holds a whole hop.
// The same re-integration is the dense output for the driver's missed-crossing checks,
// and for samples where interpolation is not trusted. Samples are otherwise interpolated
// (reference/hermite_dense.h) and steps pass them: rk8pd has no dense output of its own,
// and ending a step on each of 300 samples cost 13 evaluations per sample, more than
// twice CVODE's whole budget. A step passes the samples (to the run's end at most) while
// the quintic and degree-7 interpolants through the last three steps agree to 1/10 of
// the tolerance in its predecessor's middle; a sample inside it is interpolated (the
// quintic) where they agree to half the tolerance there, else integrated, and the next
// step ends on the next sample again. The interpolants use only the values and
// derivatives at step ends, which rk8pd computes anyway (no evaluation); after a root or
// a restart they wait for three steps of the new segment.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include "reference/backend.h"
#include "reference/bracket_root.h"
#include "reference/hermite_dense.h"

namespace eulerlab {

namespace {

constexpr double kEventTimeTolerance = 1e-13;  // s
// A sample is interpolated when the two interpolants differ by at most this fraction of
// the step tolerance (hermite_dense.h). The fractions were chosen on book-text (40
// particles, rtol 1e-13 to 1e-5; README "What the reference costs"): stricter ones end
// more steps on samples; 1/100 and 1/10, for instance, cost 6,035 evaluations against
// 5,950 at rtol 1e-13 and 4,428 against 4,281 at 1e-6 (5,368 against 5,401 at 1e-10).
constexpr double kTrust = 0.5;
// The next step may pass samples when the interpolants agree this well in the middle of
// the current one (the next step can be longer: the difference grows as h^6).
constexpr double kTrustAhead = 0.1;
// How far from its anchor probe near_root_state takes an RK4 step, as a fraction of the
// step being searched (the derivation is there).
constexpr double kNearSpan = 1e-3;

int gsl_rhs(double t, const double y[], double dydt[], void* params) {
    auto* p = static_cast<ParticleProblem*>(params);
    return particle_rhs(*p, t, y, dydt) ? GSL_SUCCESS : GSL_EBADFUNC;
}

// GSL's default error handler aborts the process; every GSL call here has its return
// code checked instead. (Process-wide, set once.)
void gsl_errors_as_codes() {
    static std::once_flag once;
    std::call_once(once, [] { gsl_set_error_handler_off(); });
}

class GslBackend final : public Backend {
public:
    explicit GslBackend(const BackendConfig& c)
        : c_(c), ga_(c.root_count), gb_(c.root_count), gr_(c.root_count), flags_(c.root_count, 0),
          // Root functions: per boundary its crossing, its turning point and its shell
          // re-approach (reference/particle_problem.h), then two contact forces.
          boundary_count_(c.boundary_count) {
        gsl_errors_as_codes();
        step_ = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 4);
        probe_ = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 4);
        control_ = gsl_odeiv2_control_standard_new(c.atol, c.rtol, 1.0, 0.0);
        evolve_ = gsl_odeiv2_evolve_alloc(4);
        if (!step_ || !probe_ || !control_ || !evolve_) throw std::runtime_error("reference solver set-up: GSL allocation failed");
        sys_ = {gsl_rhs, nullptr, 4, nullptr};
    }

    ~GslBackend() override {
        gsl_odeiv2_evolve_free(evolve_);
        gsl_odeiv2_control_free(control_);
        gsl_odeiv2_step_free(probe_);
        gsl_odeiv2_step_free(step_);
    }

    void start(ParticleProblem& p, double t0, const double* y0) override {
        if (p_ != &p || p.id != id_) {
            h_ = 0.0;  // a new particle: forget the step size, so that results do not
                       // depend on which particles this backend integrated before
            rhs_base_ = p.rhs_calls;
        }
        p_ = &p;
        id_ = p.id;
        sys_.params = &p;
        check(gsl_odeiv2_evolve_reset(evolve_), "gsl_odeiv2_evolve_reset");
        check(gsl_odeiv2_step_reset(step_), "gsl_odeiv2_step_reset");
        t_ = ta_ = t0;
        forget_step_start();
        std::copy(y0, y0 + 4, y_);
        std::copy(y0, y0 + 4, ya_);
        f_now_valid_ = false;
        roots_at(y_, t_, ga_.data());
        if (h_ <= 0.0) h_ = 1e-3;
        forget_history();
    }

    Advance advance(double tout) override {
        for (long n = 0; n < c_.max_steps; ++n) {
            if (pending_) {
                if (root_pending_ && t_root_ <= tout) return at_root();
                if (tout < tb_) return sample(tout);
                consume_step();  // the step ends at or before tout, with no root
                if (t_ == tout) {
                    Advance out;
                    out.t = t_;
                    std::copy(y_, y_ + 4, out.y.begin());
                    return out;
                }
            }
            take_step(tout);
        }
        fail_segment(*p_, t_, "GSL: too many steps between two outputs");
    }

    void state_at(double t, double* y) override { probe(t, y); }
    double step_start() override { return ta_; }

    void collect(ReferenceStats& s) override {
        s.steps += steps_;
        s.root_evals += root_evals_;
        s.rhs_evals += p_ ? p_->rhs_calls - rhs_base_ : 0;
        s.interpolated += interpolated_;
        steps_ = root_evals_ = interpolated_ = 0;
        if (p_) rhs_base_ = p_->rhs_calls;
    }

private:
    // One accepted step from the current point (t_, y_): to tout while samples end steps,
    // else as far as the control allows (to the run's end at most). Its roots are
    // located at once; the step is then pending until advance has returned everything
    // in it.
    void take_step(double tout) {
        ta_ = t_;
        forget_step_start();
        std::copy(y_, y_ + 4, ya_);
        const double target = free_steps_ ? std::max(tout, c_.t_end) : tout;
        double t = t_;
        double y[4];
        std::copy(y_, y_ + 4, y);
        const double h_before = std::min(h_, c_.max_step);
        const double cap = hop_cap(h_before);
        double h = std::min(h_before, cap);
        const int status = gsl_odeiv2_evolve_apply(evolve_, control_, step_, &sys_, &t, target, &h, y);
        if (status != GSL_SUCCESS)
            fail_segment(*p_, t, std::string("gsl_odeiv2_evolve_apply failed: ") + gsl_strerror(status));
        ++steps_;
        // A step cut short to land on the target, or to the hop cap, says nothing about
        // the step size the solution allows: keep the previous suggestion.
        const bool cut = (t == target && target - ta_ < h_before) || (cap < h_before && t - ta_ >= cap);
        h_ = cut ? std::max(h, h_before) : h;
        f_now_valid_ = false;
        // The evolve object holds f at both ends of the step it took (dydt_in, dydt_out):
        // the probes' first stage and the interpolants' derivatives, at no evaluation.
        std::copy(evolve_->dydt_in, evolve_->dydt_in + 4, fa_);
        fa_valid_ = true;
        tb_ = t;
        std::copy(y, y + 4, yb_);
        std::copy(evolve_->dydt_out, evolve_->dydt_out + 4, fb_);
        roots_at(yb_, tb_, gb_.data());
        root_pending_ = locate_earliest(tb_, yb_, t_root_);
        pending_ = true;
        // Whether the next step may pass samples: the interpolants agree to kTrustAhead of
        // the tolerance in the middle of this one.
        if (c_.dense_output && history_ == 2) {
            const double tm = 0.5 * (ta_ + tb_);
            State4 q;
            free_steps_ = interpolation_trusted(tm, q, kTrustAhead);
        }
    }

    // The pending step ends at or before the next output and has no root: its end is the
    // current point, and its start the previous one of the interpolants.
    void consume_step() {
        older_ = previous_;
        previous_.t = ta_;
        std::copy(ya_, ya_ + 4, previous_.y.begin());
        std::copy(fa_, fa_ + 4, previous_.f.begin());
        history_ = std::min(history_ + 1, 2);
        t_ = tb_;
        std::copy(yb_, yb_ + 4, y_);
        ga_ = gb_;
        std::copy(fb_, fb_ + 4, f_now_);
        f_now_valid_ = true;
        pending_ = false;
    }

    // The longest next step that cannot hold a whole hop off an obstacle. A particle
    // leaving an obstacle's surface (gap >= 0, rate > 0) and pulled back (the gap's
    // acceleration a.n + |v_t|²/|p - c| < 0) can rise, fall back in and, on a curved
    // surface, leave it again, all within one step: neither the gap (>= 0 at both ends)
    // nor its rate (> 0 at both ends, a maximum and a minimum cancelling) then changes
    // sign, and the contact is never seen (tests/test_reference_hop.cpp: 9.1e-5 m deep
    // on book-text). A step no longer than the parabola's time back to the surface ends
    // after the maximum (the rate < 0 there, so the minimum is one sign change) or inside
    // (the gap < 0). Obstacles only: a line, once re-entered, is not left again.
    double hop_cap(double h) {
        const double speed2 = y_[2] * y_[2] + y_[3] * y_[3];
        const double reach = 2.0 * std::sqrt(speed2) * h;
        double cap = std::numeric_limits<double>::infinity();
        for (int b = 0; b < boundary_count_; ++b) {
            if ((*p_->boundaries)[b].kind != BoundaryKind::obstacle || p_->masked[b]) continue;
            double rate = 0.0;
            const double gap = boundary_and_rate(*p_, b, y_, rate);
            if (!(gap >= 0.0 && gap < reach && rate > 0.0)) continue;  // not leaving it, or out of reach
            const double* f = derivative_now();
            const double px = p_->ax[b] + y_[0], py = p_->ay[b] + y_[1];
            const double d = std::sqrt(px * px + py * py);
            const double pull = -((f[2] * px + f[3] * py) / d + (speed2 - rate * rate) / d);
            if (!(pull > 0.0)) continue;  // curving away from the surface
            cap = std::min(cap, (rate + std::sqrt(rate * rate + 2.0 * pull * gap)) / pull);
        }
        return cap;
    }

    // f(t_, y_): the last consumed step's end derivative, else evaluated.
    const double* derivative_now() {
        if (!f_now_valid_) {
            rhs_or_fail(t_, y_, f_now_);
            f_now_valid_ = true;
        }
        return f_now_;
    }

    // A sample inside the pending step (before its root, if any): the quintic when the
    // interpolants agree, else the exact re-integration.
    Advance sample(double tout) {
        Advance out;
        out.t = tout;
        State4 q;
        if (history_ == 2 && interpolation_trusted(tout, q, kTrust)) {
            out.y = q;
            ++interpolated_;
        } else {
            probe(tout, out.y.data());
            free_steps_ = false;
        }
        return out;
    }

    // The pending step's root: the integration goes on from it.
    Advance at_root() {
        pending_ = false;
        Advance out;
        out.t = t_root_;
        out.root = true;
        probe(t_root_, y_);
        t_ = t_root_;
        f_now_valid_ = false;
        // The evolve object keeps the derivative at the end of its last step as the
        // first stage of the next one. The integration goes on from the root instead,
        // inside that step: with the stale derivative the next step's error estimate is
        // wrong by h·|f(tb) - f(t_root)|, and the control halved the step some twenty
        // times before it passed (then regrew it by 5x a step). Forgetting it costs one
        // evaluation.
        check(gsl_odeiv2_evolve_reset(evolve_), "gsl_odeiv2_evolve_reset");
        std::copy(y_, y_ + 4, out.y.begin());
        roots_at(y_, t_, ga_.data());
        out.flags = flags_;
        forget_history();
        return out;
    }

    void forget_history() {
        pending_ = root_pending_ = free_steps_ = false;
        history_ = 0;
    }

    // The quintic through the previous step's start and the pending step's ends at t, in
    // q; true if the degree-7 one through the step before as well agrees with it to the
    // given fraction of the step tolerance (GSL's standard control: atol + rtol |y|) in
    // every component.
    bool interpolation_trusted(double t, State4& q, double fraction) const {
        const HermitePoint a = step_point(ta_, ya_, fa_), b = step_point(tb_, yb_, fb_);
        q = hermite_quintic(previous_, a, b, t);
        const State4 c = hermite_septic(older_, previous_, a, b, t);
        for (int i = 0; i < 4; ++i)
            if (!(std::fabs(q[i] - c[i]) <= fraction * (c_.atol + c_.rtol * std::fabs(q[i])))) return false;
        return true;
    }

    void check(int status, const char* call) {
        if (status != GSL_SUCCESS) fail_segment(*p_, t_, std::string(call) + " failed: " + gsl_strerror(status));
    }

    void roots_at(const double* y, double t, double* g) {
        ++root_evals_;
        if (!particle_roots(*p_, t, y, g)) fail_segment(*p_, t, "non-finite root function");
    }

    // f(ta, ya), the first stage of every probe from the step start: evaluated once per
    // step (rk8pd takes it as dydt_in and gives the same numbers as evaluating it itself).
    const double* start_derivative() {
        if (!fa_valid_) {
            rhs_or_fail(ta_, ya_, fa_);
            fa_valid_ = true;
        }
        return fa_;
    }

    // Dense output: y(t) for t in [ta, t_] by one rk8pd step from (ta, ya). The probes of
    // the current step are kept: the root returned is a time Brent has already probed.
    void probe(double t, double* y) {
        std::copy(ya_, ya_ + 4, y);
        const double h = t - ta_;
        if (h == 0.0 || kept_state(t, y)) return;
        double yerr[4];
        check(gsl_odeiv2_step_reset(probe_), "gsl_odeiv2_step_reset");
        const int status = gsl_odeiv2_step_apply(probe_, ta_, h, y, yerr, start_derivative(), nullptr, &sys_);
        if (status != GSL_SUCCESS) fail_segment(*p_, t, std::string("gsl_odeiv2_step_apply failed: ") + gsl_strerror(status));
        probes_.push_back({t, {y[0], y[1], y[2], y[3]}});
    }

    // A state of this step already computed at t (a probe or a near-root RK4 step), in y.
    bool kept_state(double t, double* y) const {
        for (const Probe& q : probes_) {
            if (q.t == t) {
                std::copy(q.y.begin(), q.y.end(), y);
                return true;
            }
        }
        return false;
    }

    // A new step start: its derivative and probes are not known yet.
    void forget_step_start() {
        fa_valid_ = false;
        anchor_valid_ = false;
        probes_.clear();
    }

    double root_value(int i, double t) {
        double y[4];
        probe(t, y);
        roots_at(y, t, gr_.data());
        return gr_[i];
    }

    // Zero is on the positive side (zero_as_positive): a function that is 0 at a segment
    // start (the particle placed on a surface) is found when it first goes negative.
    bool crosses(int i) const {
        const bool a = ga_[i] >= 0.0, b = gb_[i] >= 0.0;
        const int dir = c_.root_directions[i];
        if (dir < 0) return a && !b;
        if (dir > 0) return !a && b;
        return a != b;
    }

    // A turning point (a minimum of boundary b's distance) matters to the driver only if
    // the distance could be negative there. Over the step the distance changes by at most
    // the path length, bounded by the step times twice the larger end speed plus the
    // speed change (the speed varies smoothly within a step; the factor 2 is the margin):
    // a boundary farther than that at both ends cannot be reached, and its minimum is
    // neither located nor reported.
    bool turning_out_of_reach(int i, double tb, const double* yb) const {
        const int b = i - boundary_count_;
        if (b < 0 || b >= boundary_count_) return false;
        const double va = std::hypot(ya_[2], ya_[3]), vb = std::hypot(yb[2], yb[3]);
        const double path = (tb - ta_) * (2.0 * std::max(va, vb) + std::hypot(yb[2] - ya_[2], yb[3] - ya_[3]));
        return std::min(ga_[b], gb_[b]) > path;
    }

    // The pending step's ends as interpolation points (f from the evolve object).
    HermitePoint step_point(double t, const double* y, const double* f) const {
        HermitePoint q;
        q.t = t;
        std::copy(y, y + 4, q.y.begin());
        std::copy(f, f + 4, q.f.begin());
        return q;
    }

    // The crossing of root function i in the step, to kEventTimeTolerance on the exact
    // (probe) solution. A boundary's crossing is first found on the Hermite position at no
    // cost in evaluations; a bracket of 1e-7 step around it (widened 30x until the exact
    // values straddle zero) leaves Brent two or three probes instead of eight or more from
    // the whole step. Other functions, and a bracket that will not close, take the step.
    double locate(int i, double tb, const double* yb) {
        const Bracket whole{ta_, tb, zero_as_positive(ga_[i]), zero_as_positive(gb_[i])};
        const auto exact = [&](double t) { return zero_as_positive(root_value(i, t)); };
        if (i < boundary_count_) {
            // The guess on the step's Hermite position: the quintic through the previous
            // step when this segment has one, else the cubic of this step (its error,
            // h^4 |d4x/dt4| / 384, is ~1e-7 m for a 0.1 s step of these scenes). Too coarse
            // for the event either way, close enough to say where to look for it; the
            // closer the guess, the fewer Newton iterations on the exact solution.
            const HermitePoint a = step_point(ta_, ya_, fa_), b = step_point(tb, yb, fb_);
            const auto cheap = [&](double t) {
                const State4 yh = history_ >= 1 ? hermite_quintic(previous_, a, b, t) : hermite_cubic(a, b, t);
                return zero_as_positive(boundary_value(*p_, i, yh.data()));
            };
            const double guess = brent_bracket(cheap, whole, kEventTimeTolerance).hi;
            double t_newton = 0.0;
            if (newton_root(i, guess, tb, whole, t_newton)) return t_newton;
            double width = 1e-7 * (tb - ta_);
            for (int k = 0; k < 4; ++k, width *= 30.0) {
                const double lo = std::max(ta_, guess - width), hi = std::min(tb, guess + width);
                const double f_lo = lo == ta_ ? whole.f_lo : exact(lo);
                if (!(f_lo > 0.0)) continue;  // the crossing is before lo
                const double f_hi = hi == tb ? whole.f_hi : exact(hi);
                if (f_hi < 0.0) return brent_bracket(exact, {lo, hi, f_lo, f_hi}, kEventTimeTolerance).hi;
            }
        }
        return brent_bracket(exact, whole, kEventTimeTolerance).hi;
    }

    // Newton's method from the Hermite guess, with the boundary's rate (its time
    // derivative, read off the velocity). The guess is off by ~1e-7 s; convergence is
    // quadratic (the error goes as (g''/2g') dt², g''/g' ~ a/v), so the second or third
    // iterate is within the tolerance. Once the correction is below half the tolerance, the
    // point is one end of a bracket one tolerance wide (on the side its sign says) and one
    // more state, just past the corrected root on the other side, checks the other end.
    // The states come from near_root_state: one probe at the guess, then short RK4 steps
    // from it. False if that check fails or the iteration does not settle (the caller
    // then searches on the probes as before).
    bool newton_root(int i, double guess, double tb, const Bracket& whole, double& t_root) {
        constexpr int kIterations = 4;
        const double tol = kEventTimeTolerance;
        anchor_valid_ = false;
        double t = guess;
        const auto value_at = [&](double tv) {
            double y[4];
            near_root_state(tv, y);
            return zero_as_positive(boundary_value(*p_, i, y));
        };
        for (int k = 0; k < kIterations; ++k) {
            double y[4];
            near_root_state(t, y);
            double rate = 0.0;
            const double value = zero_as_positive(boundary_and_rate(*p_, i, y, rate));
            if (!(rate < 0.0) || !std::isfinite(value)) return false;  // not falling through zero here
            const double dt = -value / rate;
            if (std::fabs(dt) <= 0.5 * tol) {
                if (value > 0.0) {  // t is the bracket's positive end
                    const double hi = std::min(tb, t + dt + 0.5 * tol);
                    const double f_hi = hi == tb ? whole.f_hi : value_at(hi);
                    if (!(f_hi < 0.0)) return false;
                    t_root = hi;
                } else {            // t is its negative end
                    const double lo = std::max(ta_, t + dt - 0.5 * tol);
                    const double f_lo = lo == ta_ ? whole.f_lo : value_at(lo);
                    if (!(f_lo > 0.0)) return false;
                    t_root = t;
                }
                return true;
            }
            t = std::clamp(t + dt, ta_, tb);
        }
        return false;
    }

    // The state at t near an event: a classical RK4 step from the anchor (a probe near the
    // root, with f there) when t is within kNearSpan of the step length from it, else a
    // probe, which becomes the anchor. A probe costs 12 evaluations, the RK4 step 3.
    // Why RK4 is enough: its local error is ~|y| (λδ)^5 for a step δ where the solution
    // varies on the time scale 1/λ, and rk8pd's is ~|y| (λh)^9 ≈ rtol |y| for its step h.
    // With δ ≤ 1e-3 h the RK4 error is below 1e-3 rtol |y| for every rtol ≥ 1e-13 the
    // reference is run at ((1e-3 rtol)^(1/5) ≥ 1e-3 rtol^(1/9) there), and far below it
    // where, as here, h is held by the samples or the maximum step rather than the error.
    // The state is kept with the probes: the root returned, and the driver's dense
    // output, give the same numbers that located it.
    void near_root_state(double t, double* y) {
        if (!c_.dense_output) {  // the old path: every state a probe
            probe(t, y);
            return;
        }
        if (anchor_valid_ && std::fabs(t - anchor_t_) <= kNearSpan * (tb_ - ta_)) {
            if (kept_state(t, y)) return;
            rk4_from_anchor(t, y);
            probes_.push_back({t, {y[0], y[1], y[2], y[3]}});
            return;
        }
        probe(t, y);
        anchor_t_ = t;
        std::copy(y, y + 4, anchor_y_);
        rhs_or_fail(t, y, anchor_f_);
        anchor_valid_ = true;
    }

    void rk4_from_anchor(double t, double* y) {
        const double d = t - anchor_t_;
        double k2[4], k3[4], k4[4], s[4];
        for (int j = 0; j < 4; ++j) s[j] = anchor_y_[j] + 0.5 * d * anchor_f_[j];
        rhs_or_fail(anchor_t_ + 0.5 * d, s, k2);
        for (int j = 0; j < 4; ++j) s[j] = anchor_y_[j] + 0.5 * d * k2[j];
        rhs_or_fail(anchor_t_ + 0.5 * d, s, k3);
        for (int j = 0; j < 4; ++j) s[j] = anchor_y_[j] + d * k3[j];
        rhs_or_fail(t, s, k4);
        for (int j = 0; j < 4; ++j) y[j] = anchor_y_[j] + d / 6.0 * (anchor_f_[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }

    void rhs_or_fail(double t, const double* y, double* f) {
        if (!particle_rhs(*p_, t, y, f)) fail_segment(*p_, t, "non-finite right-hand side");
    }

    // Locates every crossing of the step [ta, tb]; the earliest one wins, and every
    // function whose root lies within the tolerance of it is flagged with it.
    bool locate_earliest(double tb, const double* yb, double& t_root) {
        found_.clear();
        std::vector<std::pair<int, double>>& found = found_;
        for (int i = 0; i < c_.root_count; ++i) {
            if (!crosses(i) || turning_out_of_reach(i, tb, yb)) continue;
            found.emplace_back(i, locate(i, tb, yb));
        }
        if (found.empty()) return false;
        t_root = tb;
        for (const auto& f : found) t_root = std::min(t_root, f.second);
        std::fill(flags_.begin(), flags_.end(), 0);
        for (const auto& f : found)
            if (f.second <= t_root + 2.0 * kEventTimeTolerance) flags_[f.first] = c_.root_directions[f.first] < 0 ? -1 : 1;
        return true;
    }

    BackendConfig c_;
    gsl_odeiv2_step* step_ = nullptr;
    gsl_odeiv2_step* probe_ = nullptr;
    gsl_odeiv2_control* control_ = nullptr;
    gsl_odeiv2_evolve* evolve_ = nullptr;
    gsl_odeiv2_system sys_{};
    ParticleProblem* p_ = nullptr;
    std::size_t id_ = static_cast<std::size_t>(-1);
    double t_ = 0.0, ta_ = 0.0, h_ = 0.0;
    double y_[4] = {0, 0, 0, 0}, ya_[4] = {0, 0, 0, 0};
    std::vector<double> ga_, gb_, gr_;
    std::vector<int> flags_;
    std::vector<std::pair<int, double>> found_;  // crossings of the step (kept: no allocation per step)
    int boundary_count_ = 0;
    double fa_[4] = {0, 0, 0, 0};  // f(ta, ya), when fa_valid_
    // The pending step [ta_, tb_] (taken, not yet returned past), its end and f there, its
    // earliest root; the previous step's start; whether steps may pass samples.
    bool pending_ = false, root_pending_ = false, free_steps_ = false;
    int history_ = 0;  // points of previous_, older_ valid (steps consumed in this segment)
    double tb_ = 0.0, t_root_ = 0.0;
    double yb_[4] = {0, 0, 0, 0}, fb_[4] = {0, 0, 0, 0};
    HermitePoint previous_, older_;
    long interpolated_ = 0;
    bool fa_valid_ = false;
    double f_now_[4] = {0, 0, 0, 0};  // f(t_, y_), when f_now_valid_ (hop_cap)
    bool f_now_valid_ = false;
    struct Probe {
        double t;
        std::array<double, 4> y;
    };
    std::vector<Probe> probes_;    // this step's probes (kept: no allocation per step)
    // The anchor of near_root_state: a probe near the event being located, and f there.
    bool anchor_valid_ = false;
    double anchor_t_ = 0.0, anchor_y_[4] = {0, 0, 0, 0}, anchor_f_[4] = {0, 0, 0, 0};
    long steps_ = 0, root_evals_ = 0, rhs_base_ = 0;
};

}  // namespace

std::unique_ptr<Backend> make_gsl_backend(const BackendConfig& c) {
    return std::make_unique<GslBackend>(c);
}

}  // namespace eulerlab
