// The hybrid driver: one particle at a time, integrate to the next output or event,
// apply the event (impulse, wrap, lift-off), re-initialise, repeat.
//
// Missed crossings. A sign change of a boundary function is found by the solver only if
// it survives to a step end; a grazing pass that enters and leaves an obstacle within
// one step does not. Its minimum distance is a root of the turning-point function (a
// single sign change, found whatever the step), so at every return (root or output) we
// check the boundaries: one that is below zero at its own minimum, or more than
// kMissDistance below zero anywhere, without having had its root, was crossed unseen.
// The crossing is then located on the dense output (Brent, from the later of the last
// check and the step start) and handled as an event at that time.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <ctime>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include "reference/backend.h"
#include "reference/bracket_root.h"
#include "reference/contact_resolution.h"
#include "reference/geometry.h"
#include "reference/particle_problem.h"
#include "reference/reference.h"

namespace eulerlab {

namespace {

constexpr double kMissDistance = 1e-9;        // m: beyond this, a boundary was crossed unseen
constexpr double kLocateTolerance = 1e-13;    // s: missed crossings, as the GSL events
constexpr int kStallLimit = 1000;             // events in a row without time advancing

struct ParticleRun {
    std::vector<ParticleState> samples;
    EventLog events;
    ReferenceStats stats;
};

bool finite(const ParticleState& s) {
    return std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.vx) && std::isfinite(s.vy);
}

ImpactEvent wrap_event(double t, std::size_t id, double v) {
    ImpactEvent e;
    e.t = t;
    e.id = id;
    e.kind = EventKind::wrap;
    e.target = -1;
    e.vn_in = e.vn_out = v;
    return e;
}

// The book's wrap: x > width -> 0, x < 0 -> width (same for y).
void wrap_into_world(const Plan<double>& plan, std::size_t id, double t, ParticleState& s, EventLog& ev) {
    const WorldDef& w = plan.world;
    if (w.wrap_x && s.x > w.width) { s.x = 0.0; ev.push_back(wrap_event(t, id, s.vx)); }
    if (w.wrap_x && s.x < 0.0) { s.x = w.width; ev.push_back(wrap_event(t, id, s.vx)); }
    if (w.wrap_y && s.y > w.height) { s.y = 0.0; ev.push_back(wrap_event(t, id, s.vy)); }
    if (w.wrap_y && s.y < 0.0) { s.y = w.height; ev.push_back(wrap_event(t, id, s.vy)); }
}

class ParticleDriver {
public:
    ParticleDriver(const Plan<double>& plan, const std::vector<Boundary>& boundaries,
                   const std::vector<double>& times, const ReferenceOptions& opt, double max_step, Backend& be,
                   std::size_t id)
        : plan_(plan), bnd_(boundaries), times_(times), opt_(opt), be_(be), id_(id),
          p_(make_problem(plan, id, boundaries, max_step, times.back())), inside_(boundaries.size(), 0) {}

    ParticleRun run() {
        ParticleRun out;
        out.samples.resize(times_.size());
        const ParticleState s0{plan_.initial.x[id_], plan_.initial.y[id_], plan_.initial.vx[id_], plan_.initial.vy[id_]};
        if (!finite(s0)) throw ReferenceFailure(id_, 0.0, "non-finite initial state " + describe_state(0.0, s0));
        out.samples[0] = s0;
        // t = 0: a particle outside a wrapping world, or touching a surface, is dealt
        // with before it moves, as the book's first step would.
        ParticleState s = s0;
        wrap_into_world(plan_, id_, 0.0, s, out.events);
        restart(0.0, s, ActiveSet{}, ActiveSet{}, out);
        out.stats.reinits = 0;  // the start is not a re-initialisation
        std::size_t k = 1;
        while (k < times_.size()) {
            const double tout = times_[k];
            if (tout - t_ <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::fabs(tout))) {
                out.samples[k++] = absolute_state(p_, y_.data());  // an event just before tout
                continue;
            }
            const double t_before = t_;
            const Advance a = be_.advance(tout);
            if (a.t > t_before) {
                idle_ = 0;
            } else if (++idle_ > kStallLimit) {
                throw ReferenceFailure(id_, a.t, "the solver makes no progress");
            }
            int missed = -1;
            const double t_miss = missed_crossing(a, missed);
            if (missed >= 0) {
                ++out.stats.recovered;
                double y[4];
                be_.state_at(t_miss, y);
                missed_flags_.assign(static_cast<std::size_t>(p_.root_count()), 0);
                missed_flags_[static_cast<std::size_t>(missed)] = -1;
                handle_event(t_miss, absolute_state(p_, y), missed_flags_, out);
                continue;
            }
            update_inside(a);
            t_ = t_check_ = a.t;
            y_ = a.y;
            if (!a.root) {
                out.samples[k++] = absolute_state(p_, a.y.data());
                continue;
            }
            if (actionable(a)) {
                handle_event(a.t, absolute_state(p_, a.y.data()), a.flags, out);
            } else if (a.t == t_before) {
                // The same root again, at the same time: SUNDIALS' rootfinding reports a
                // function that is exactly zero at its last root and nonzero just after
                // as a new root there, every time (seen after a tangential lift-off, gap
                // and its rate both ~1e-25). A fresh start treats such functions as
                // inactive. The contacts it touches are not captured again there.
                ActiveSet released;
                for (int b = 0; b < nb(); ++b)
                    if (a.flags[b] != 0 && bnd_[b].is_contact()) released.add(bnd_[b].contact);
                restart(a.t, absolute_state(p_, a.y.data()), p_.active, released, out);
                ++out.stats.restarts_repeat_root;
            }
        }
        be_.collect(out.stats);
        out.stats.rhs_calls = p_.rhs_calls;
        out.stats.events = static_cast<long>(out.events.size());
        return out;
    }

private:
    int nb() const { return static_cast<int>(bnd_.size()); }

    // Resolves contacts at (t, s) and starts a new segment there.
    void restart(double t, ParticleState s, const ActiveSet& active, const ActiveSet& released, ParticleRun& out,
                 const std::vector<int>& returns = {}) {
        const ResolveOutcome r =
            resolve_contacts(plan_, id_, t, s, active, released, returns, opt_.rest_speed, out.events);
        if (r.fallback) ++out.stats.fallbacks;
        if (!finite(r.state)) throw ReferenceFailure(id_, t, "non-finite state after contact resolution");
        if (static_cast<long>(out.events.size()) > opt_.max_events)
            throw ReferenceFailure(id_, t, "more than max_events events");
        stall_ = (t - t_last_event_ <= 1e-12 * std::max(1.0, std::fabs(t))) ? stall_ + 1 : 0;
        if (stall_ > kStallLimit)
            throw ReferenceFailure(id_, t, "event storm: " + std::to_string(kStallLimit) + " events without time advancing");
        t_last_event_ = t;
        if (started_) be_.collect(out.stats);  // before re-initialising resets the solver's counters
        started_ = true;
        double y0[4];
        begin_segment(p_, r.state, r.active, y0);
        for (int b = 0; b < nb(); ++b) inside_[b] = !p_.masked[b] && boundary_value(p_, b, y0) < 0.0;
        be_.start(p_, t, y0);
        ++out.stats.reinits;
        t_ = t_check_ = t;
        std::copy(y0, y0 + 4, y_.begin());
    }

    // Only a downward crossing (flag -1) is an event of a boundary or a lift-off: SUNDIALS
    // can also flag, with +1, a function that leaves an exact zero (a particle just put on
    // the edge x = 0 after a wrap), and acting on that would wrap it straight back.
    static bool down(int flag) { return flag < 0; }

    bool wraps_outward(const Boundary& b, const ParticleState& s) const {
        switch (b.kind) {
            case BoundaryKind::x_high: return s.vx > 0.0;
            case BoundaryKind::x_low: return s.vx < 0.0;
            case BoundaryKind::y_high: return s.vy > 0.0;
            case BoundaryKind::y_low: return s.vy < 0.0;
            default: return false;
        }
    }

    // Obstacles whose re-approach root (a maximum of the distance inside the shell) is
    // flagged while the particle is inside that shell.
    std::vector<int> shell_returns(std::span<const int> flags, const ParticleState& s) const {
        std::vector<int> out;
        for (int b = 0; b < nb(); ++b) {
            if (p_.shell_masked[b] || !down(flags[p_.shell_root(b)])) continue;
            const std::size_t k = static_cast<std::size_t>(bnd_[b].contact);
            const double d = std::hypot(s.x - plan_.obstacles.cx[k], s.y - plan_.obstacles.cy[k]);
            if (d < contact_shell(plan_, id_, k)) out.push_back(bnd_[b].contact);
        }
        return out;
    }

    void handle_event(double t, ParticleState s, std::span<const int> flags, ParticleRun& out) {
        const std::size_t events_before = out.events.size();
        const ParticleState s_before = s;
        const ActiveSet active_before = p_.active;
        ActiveSet active = p_.active, released;
        for (int j = 0; j < p_.active.n; ++j) {
            if (down(flags[2 * nb() + j])) {
                released.add(p_.active.contact[j]);
                active.remove(p_.active.contact[j]);
            }
        }
        bool wrapped_x = false, wrapped_y = false;
        const WorldDef& w = plan_.world;
        for (int b = 0; b < nb(); ++b) {
            if (!down(flags[b]) || !wraps_outward(bnd_[b], s)) continue;
            switch (bnd_[b].kind) {
                case BoundaryKind::x_high: s.x = 0.0; wrapped_x = true; out.events.push_back(wrap_event(t, id_, s.vx)); break;
                case BoundaryKind::x_low: s.x = w.width; wrapped_x = true; out.events.push_back(wrap_event(t, id_, s.vx)); break;
                case BoundaryKind::y_high: s.y = 0.0; wrapped_y = true; out.events.push_back(wrap_event(t, id_, s.vy)); break;
                case BoundaryKind::y_low: s.y = w.height; wrapped_y = true; out.events.push_back(wrap_event(t, id_, s.vy)); break;
                default: break;
            }
        }
        // A wrap moves the particle away from the obstacles it was on (the ground is
        // invariant under an x wrap).
        if (wrapped_x || wrapped_y) {
            ActiveSet kept;
            for (int j = 0; j < active.n; ++j)
                if (active.contact[j] == kGroundContact && !wrapped_y) kept.add(kGroundContact);
            active = kept;
        }
        restart(t, s, active, released, out, shell_returns(flags, s));
        count_restart(events_before, s_before, active_before, out);
    }

    // Which cause this event's re-initialisation had (ReferenceStats::restarts_*).
    void count_restart(std::size_t events_before, const ParticleState& s_before, const ActiveSet& active_before,
                       ParticleRun& out) const {
        bool obstacle = false, ground = false, wrap = false;
        for (std::size_t k = events_before; k < out.events.size(); ++k) {
            obstacle |= out.events[k].kind == EventKind::obstacle;
            ground |= out.events[k].kind == EventKind::ground;
            wrap |= out.events[k].kind == EventKind::wrap;
        }
        const ParticleState now = absolute_state(p_, y_.data());
        const bool same_state = now.x == s_before.x && now.y == s_before.y && now.vx == s_before.vx && now.vy == s_before.vy;
        bool same_contacts = p_.active.n == active_before.n;
        for (int j = 0; j < p_.active.n; ++j) same_contacts = same_contacts && active_before.has(p_.active.contact[j]);
        if (obstacle) ++out.stats.restarts_obstacle;
        else if (ground) ++out.stats.restarts_ground;
        else if (wrap) ++out.stats.restarts_wrap;
        else if (!same_contacts) ++out.stats.restarts_contacts;
        else if (same_state) ++out.stats.restarts_unchanged;
        else ++out.stats.restarts_placed;
    }

    // A root worth a re-initialisation: a lift-off, a wrap, or a contact reached while
    // approaching it (a tangential touch, v.n ~ 0, is not an impact).
    bool actionable(const Advance& a) const {
        for (int j = 0; j < p_.active.n; ++j)
            if (down(a.flags[2 * nb() + j])) return true;
        const ParticleState s = absolute_state(p_, a.y.data());
        if (!shell_returns(a.flags, s).empty()) return true;
        for (int b = 0; b < nb(); ++b) {
            if (!down(a.flags[b])) continue;
            if (bnd_[b].is_wrap()) {
                if (wraps_outward(bnd_[b], s)) return true;
                continue;
            }
            const ContactGeometry g = contact_geometry(plan_, id_, bnd_[b].contact, s.x, s.y);
            if (s.vx * g.nx + s.vy * g.ny < -kApproachSpeed) return true;
        }
        return false;
    }

    // Returns the time of the earliest missed crossing and its boundary (missed >= 0).
    double missed_crossing(const Advance& a, int& missed) {
        double best = std::numeric_limits<double>::infinity();
        double t_lo = -1.0;
        const double moved = std::sqrt(a.y[0] * a.y[0] + a.y[1] * a.y[1]);
        for (int b = 0; b < nb(); ++b) {
            if (p_.masked[b] || inside_[b]) continue;
            if (a.root && a.flags[b] != 0) continue;  // its crossing, found by the solver
            // A boundary at least 1 um away (particle_problem.h, origin_gap) is not crossed.
            if (p_.origin_gap[b] - moved > 1e-6) continue;
            const double v = boundary_value(p_, b, a.y.data());
            const bool at_minimum = a.root && a.flags[nb() + b] != 0;
            if (!(v < (at_minimum ? 0.0 : -kMissDistance))) continue;
            if (t_lo < 0.0) t_lo = std::max(t_check_, be_.step_start());
            const double t = locate_entry(b, std::min(t_lo, a.t), a.t);
            if (t < best) {
                best = t;
                missed = b;
            }
        }
        return best;
    }

    double boundary_at(int b, double t) {
        double y[4];
        be_.state_at(t, y);
        return boundary_value(p_, b, y);
    }

    // The first time in [lo, hi] boundary b goes from >= 0 to < 0, on the dense output.
    double locate_entry(int b, double lo, double hi) {
        auto f = [&](double t) { return zero_as_positive(boundary_at(b, t)); };
        double f_lo = f(lo);
        if (!(f_lo > 0.0)) {
            // Already on the wrong side at lo: the crossing is the first positive-to-negative
            // change on a grid, or lo itself if there is none.
            constexpr int kGrid = 32;
            double prev_t = lo, prev_v = f_lo;
            bool found = false;
            for (int j = 1; j <= kGrid && !found; ++j) {
                const double t = j == kGrid ? hi : lo + (hi - lo) * j / kGrid;
                const double v = f(t);
                if (prev_v > 0.0 && v < 0.0) {
                    lo = prev_t;
                    f_lo = prev_v;
                    hi = t;
                    found = true;
                }
                prev_t = t;
                prev_v = v;
            }
            if (!found) return lo;
        }
        const Bracket r = brent_bracket(f, {lo, hi, f_lo, f(hi)}, kLocateTolerance);
        return r.hi;
    }

    void update_inside(const Advance& a) {
        for (int b = 0; b < nb(); ++b)
            if (inside_[b] && boundary_value(p_, b, a.y.data()) >= 0.0) inside_[b] = 0;
    }

    const Plan<double>& plan_;
    const std::vector<Boundary>& bnd_;
    const std::vector<double>& times_;
    const ReferenceOptions& opt_;
    Backend& be_;
    std::size_t id_;
    ParticleProblem p_;
    std::vector<char> inside_;  // on the wrong side since the segment start (spawned inside, ...)
    std::vector<int> missed_flags_;  // flags of a missed crossing (kept: no allocation per event)
    double t_ = 0.0, t_check_ = 0.0;
    std::array<double, 4> y_{};
    double t_last_event_ = -std::numeric_limits<double>::infinity();
    int stall_ = 0;
    int idle_ = 0;          // advances in a row that did not move time forward
    bool started_ = false;  // the backend holds this particle's counters
};

void validate(const Plan<double>& plan, const std::vector<double>& times, const ReferenceOptions& opt) {
    if (times.empty() || times[0] != 0.0) throw std::invalid_argument("reference: sample times must start at 0");
    for (std::size_t k = 1; k < times.size(); ++k)
        if (!(times[k] > times[k - 1]) || !std::isfinite(times[k]))
            throw std::invalid_argument("reference: sample times must be finite and increasing");
    if (!(opt.rtol > 0.0) || !(opt.atol > 0.0)) throw std::invalid_argument("reference: rtol and atol must be positive");
    if (!(opt.rest_speed >= 0.0)) throw std::invalid_argument("reference: rest_speed must be >= 0");
    if (!(opt.max_step >= 0.0)) throw std::invalid_argument("reference: max_step must be >= 0 (0: automatic)");
    if (opt.threads < 1) throw std::invalid_argument("reference: threads must be >= 1");
    if (plan.wind && plan.wind->model == WindModel::book && plan.wind->force.size() != plan.particle_count())
        throw std::invalid_argument("reference: plan's book wind has no force per particle");
}

std::unique_ptr<Backend> make_backend(ReferenceSolver s, const BackendConfig& c) {
    switch (s) {
        case ReferenceSolver::cvode_adams: return make_cvode_backend(c, false);
        case ReferenceSolver::cvode_bdf: return make_cvode_backend(c, true);
        case ReferenceSolver::arkode_erk: return make_arkode_backend(c);
        case ReferenceSolver::gsl_rk8pd: return make_gsl_backend(c);
    }
    throw std::invalid_argument("reference: unknown solver");
}

double thread_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

ReferenceResult integrate_reference(const Plan<double>& plan, const std::vector<double>& sample_times,
                                    const ReferenceOptions& opt) {
    validate(plan, sample_times, opt);
    const std::vector<Boundary> boundaries = plan_boundaries(plan);
    BackendConfig cfg;
    cfg.rtol = opt.rtol;
    cfg.atol = opt.atol;
    cfg.max_step = opt.max_step > 0.0 ? opt.max_step : automatic_max_step(plan, sample_times.back());
    cfg.max_steps = opt.max_steps_per_sample;
    cfg.t_end = sample_times.back();
    cfg.dense_output = opt.dense_output;
    const bool shells = plan_has_shells(plan);
    cfg.boundary_count = static_cast<int>(boundaries.size());
    cfg.root_count = root_function_count(cfg.boundary_count, shells);
    cfg.root_directions = root_directions(cfg.boundary_count, shells);
    cfg.shells = shells;

    const std::size_t n = plan.particle_count();
    std::vector<ParticleRun> runs(n);
    std::vector<std::exception_ptr> errors(n);
    std::atomic<std::size_t> next{0}, first_failed{n};
    std::mutex cpu_mutex;
    double cpu = 0.0;
    // Particles are handed out dynamically; each result depends on its particle only (every
    // backend forgets everything at a particle start), so the output does not depend on
    // the thread count. After a failure, only particles before it are still integrated, so
    // the failure reported is always the first particle's that fails.
    auto worker = [&] {
        const double c0 = thread_cpu_seconds();
        std::unique_ptr<Backend> be = make_backend(opt.solver, cfg);
        for (std::size_t i = next++; i < n; i = next++) {
            if (i > first_failed.load()) continue;
            try {
                runs[i] = ParticleDriver(plan, boundaries, sample_times, opt, cfg.max_step, *be, i).run();
            } catch (...) {
                errors[i] = std::current_exception();
                std::size_t f = first_failed.load();
                while (i < f && !first_failed.compare_exchange_weak(f, i)) {}
            }
        }
        const std::lock_guard<std::mutex> lock(cpu_mutex);
        cpu += thread_cpu_seconds() - c0;
    };
    const int threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(opt.threads), std::max<std::size_t>(n, 1)));
    if (threads <= 1) {
        worker();
    } else {
        std::vector<std::thread> pool;
        for (int k = 0; k < threads; ++k) pool.emplace_back(worker);
        for (std::thread& th : pool) th.join();
    }
    for (std::size_t i = 0; i < n; ++i)
        if (errors[i]) std::rethrow_exception(errors[i]);

    ReferenceResult out;
    out.trajectory.t = sample_times;
    out.trajectory.samples.resize(sample_times.size());
    for (std::size_t k = 0; k < sample_times.size(); ++k) {
        State<double>& st = out.trajectory.samples[k];
        st.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const ParticleState& s = runs[i].samples[k];
            st.x[i] = s.x;
            st.y[i] = s.y;
            st.vx[i] = s.vx;
            st.vy[i] = s.vy;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        out.trajectory.events.insert(out.trajectory.events.end(), runs[i].events.begin(), runs[i].events.end());
        out.stats += runs[i].stats;
    }
    // By time, then particle id (the concatenation is in id order; the sort is stable).
    std::stable_sort(out.trajectory.events.begin(), out.trajectory.events.end(),
                     [](const ImpactEvent& a, const ImpactEvent& b) { return a.t < b.t; });
    out.stats.cpu_seconds = cpu;
    return out;
}

}  // namespace eulerlab
