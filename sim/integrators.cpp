#include "sim/integrators.h"

#include <algorithm>
#include <cmath>

#include "sim/drag_scale.h"
#include "sim/forces.h"
#include "sim/fused_kick.h"
#include "sim/isa.h"

namespace eulerlab {

namespace {

// Forces of all present effects at velocities (vx, vy) into scratch (fx, fy); for a
// particle that the one-step impact force acts on, that force replaces them (the book,
// contact_loads "drop") or is added to them ("keep": ix, iy are 0 where nothing hit).
template <class T>
void select_impacts(std::size_t n, const unsigned char* __restrict hit, const T* __restrict ix,
                    const T* __restrict iy, T* __restrict fx, T* __restrict fy) {
    for (std::size_t i = 0; i < n; ++i) {
        fx[i] = hit[i] ? ix[i] : fx[i];
        fy[i] = hit[i] ? iy[i] : fy[i];
    }
}

template <class T>
void add_impacts(std::size_t n, const T* __restrict ix, const T* __restrict iy, T* __restrict fx,
                 T* __restrict fy) {
    for (std::size_t i = 0; i < n; ++i) {
        fx[i] += ix[i];
        fy[i] += iy[i];
    }
}

template <class T>
bool keeps_loads(const World<T>& w) {
    return w.plan->run.contact_loads == ContactLoads::keep;
}

template <class T>
void eval_forces(World<T>& w, const ForcePipeline<T>& pipe, const T* vx, const T* vy,
                 bool impacts_as_forces) {
    StepScratch<T>& sc = w.scratch;
    const std::size_t n = w.state.size();
    pipe.run({w.plan, vx, vy, sc.fx.data(), sc.fy.data(), n});
    if (!impacts_as_forces) return;
    if (keeps_loads(w)) add_impacts(n, sc.ix.data(), sc.iy.data(), sc.fx.data(), sc.fy.data());
    else select_impacts(n, sc.hit.data(), sc.ix.data(), sc.iy.data(), sc.fx.data(), sc.fy.data());
}

// Loop kernels take their arrays as __restrict parameters: GCC honours restrict on
// parameters, and without it a loop over seven arrays needs more run-time overlap checks
// than it will emit, and stays scalar.
template <class T>
void kick_then_drift(std::size_t n, T h, const T* __restrict fx, const T* __restrict fy, const T* __restrict m,
                     T* __restrict x, T* __restrict y, T* __restrict vx, T* __restrict vy) {
    for (std::size_t i = 0; i < n; ++i) {
        vx[i] = vx[i] + (fx[i] / m[i]) * h;
        vy[i] = vy[i] + (fy[i] / m[i]) * h;
        x[i] = x[i] + vx[i] * h;
        y[i] = y[i] + vy[i] * h;
    }
}

template <class T>
void drift_then_kick(std::size_t n, T h, const T* __restrict fx, const T* __restrict fy, const T* __restrict m,
                     T* __restrict x, T* __restrict y, T* __restrict vx, T* __restrict vy) {
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = x[i] + vx[i] * h;
        y[i] = y[i] + vy[i] * h;
        vx[i] = vx[i] + (fx[i] / m[i]) * h;
        vy[i] = vy[i] + (fy[i] / m[i]) * h;
    }
}

// The book's UpdateBodyEuler: a = F/m; v += a dt; p += v dt (the new v).
template <class T>
void update_symplectic(World<T>& w, T h, bool imp, bool keep_previous) {
    if (fused_kick_then_drift(w, h, imp, keep_previous)) return;
    State<T>& s = w.state;
    eval_forces(w, w.forces, s.vx.data(), s.vy.data(), imp);
    if (keep_previous) {
        std::copy(s.x.begin(), s.x.end(), w.px.begin());
        std::copy(s.y.begin(), s.y.end(), w.py.begin());
    }
    kick_then_drift(s.size(), h, w.scratch.fx.data(), w.scratch.fy.data(), w.plan->props.mass.data(), s.x.data(),
                    s.y.data(), s.vx.data(), s.vy.data());
}

// Explicit Euler: the position moves with the velocity at the start of the step.
template <class T>
void update_explicit_euler(World<T>& w, T h, bool imp) {
    State<T>& s = w.state;
    eval_forces(w, w.forces, s.vx.data(), s.vy.data(), imp);
    drift_then_kick(s.size(), h, w.scratch.fx.data(), w.scratch.fy.data(), w.plan->props.mass.data(), s.x.data(),
                    s.y.data(), s.vx.data(), s.vy.data());
}

// The multi-stage loops as kernels over __restrict arrays, compiled for each instruction
// set path (sim/isa.h): read through the scratch's vectors, every store could alias the
// next load, and the loops stayed scalar. The same operations in the same order.
template <class T>
EULERLAB_HOT_INLINE inline void heun_predict(std::size_t n, T h, const T* __restrict fx, const T* __restrict fy,
                                             const T* __restrict m, const T* __restrict vx, const T* __restrict vy,
                                             T* __restrict ax, T* __restrict ay, T* __restrict svx, T* __restrict svy) {
    for (std::size_t i = 0; i < n; ++i) {
        ax[i] = fx[i] / m[i];
        ay[i] = fy[i] / m[i];
        svx[i] = vx[i] + ax[i] * h;
        svy[i] = vy[i] + ay[i] * h;
    }
}

template <class T>
EULERLAB_HOT_INLINE inline void heun_correct(std::size_t n, T half, const T* __restrict fx, const T* __restrict fy,
                                             const T* __restrict m, const T* __restrict ax, const T* __restrict ay,
                                             const T* __restrict svx, const T* __restrict svy, T* __restrict x,
                                             T* __restrict y, T* __restrict vx, T* __restrict vy) {
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = x[i] + (vx[i] + svx[i]) * half;
        y[i] = y[i] + (vy[i] + svy[i]) * half;
        vx[i] = vx[i] + (ax[i] + fx[i] / m[i]) * half;
        vy[i] = vy[i] + (ay[i] + fy[i] / m[i]) * half;
    }
}

// Improved Euler (Heun): predictor with the start slope, corrector with the average.
template <class T>
void update_heun(World<T>& w, T h, bool imp) {
    State<T>& s = w.state;
    StepScratch<T>& sc = w.scratch;
    const T* m = w.plan->props.mass.data();
    const std::size_t n = s.size();
    const T half = h / T(2);
    eval_forces(w, w.forces, s.vx.data(), s.vy.data(), imp);
    with_active_isa([&]() EULERLAB_HOT_INLINE {
        heun_predict(n, h, sc.fx.data(), sc.fy.data(), m, s.vx.data(), s.vy.data(), sc.ax_sum.data(),
                     sc.ay_sum.data(), sc.svx.data(), sc.svy.data());
    });
    eval_forces(w, w.forces, sc.svx.data(), sc.svy.data(), imp);
    with_active_isa([&]() EULERLAB_HOT_INLINE {
        heun_correct(n, half, sc.fx.data(), sc.fy.data(), m, sc.ax_sum.data(), sc.ay_sum.data(), sc.svx.data(),
                     sc.svy.data(), s.x.data(), s.y.data(), s.vx.data(), s.vy.data());
    });
}

// RK4's sums: a_sum, v_sum (accelerations and velocities, weighted) and the trial velocity.
template <class T>
struct Rk4Sums {
    T* __restrict ax;
    T* __restrict ay;
    T* __restrict vx;
    T* __restrict vy;
    T* __restrict svx;
    T* __restrict svy;
};

template <class T>
EULERLAB_HOT_INLINE inline void rk4_first(std::size_t n, T half, const T* __restrict fx, const T* __restrict fy,
                                          const T* __restrict m, const T* __restrict vx, const T* __restrict vy,
                                          Rk4Sums<T> u) {
    for (std::size_t i = 0; i < n; ++i) {
        const T ax = fx[i] / m[i], ay = fy[i] / m[i];
        u.ax[i] = ax;
        u.ay[i] = ay;
        u.vx[i] = vx[i];
        u.vy[i] = vy[i];
        u.svx[i] = vx[i] + ax * half;
        u.svy[i] = vy[i] + ay * half;
    }
}

template <class T>
EULERLAB_HOT_INLINE inline void rk4_middle(std::size_t n, T step, const T* __restrict fx, const T* __restrict fy,
                                           const T* __restrict m, const T* __restrict vx, const T* __restrict vy,
                                           Rk4Sums<T> u) {
    for (std::size_t i = 0; i < n; ++i) {
        const T ax = fx[i] / m[i], ay = fy[i] / m[i];
        u.ax[i] += T(2) * ax;
        u.ay[i] += T(2) * ay;
        u.vx[i] += T(2) * u.svx[i];
        u.vy[i] += T(2) * u.svy[i];
        u.svx[i] = vx[i] + ax * step;
        u.svy[i] = vy[i] + ay * step;
    }
}

template <class T>
EULERLAB_HOT_INLINE inline void rk4_last(std::size_t n, T sixth, const T* __restrict fx, const T* __restrict fy,
                                         const T* __restrict m, Rk4Sums<T> u, T* __restrict x, T* __restrict y,
                                         T* __restrict vx, T* __restrict vy) {
    for (std::size_t i = 0; i < n; ++i) {
        u.ax[i] += fx[i] / m[i];
        u.ay[i] += fy[i] / m[i];
        u.vx[i] += u.svx[i];
        u.vy[i] += u.svy[i];
        x[i] = x[i] + u.vx[i] * sixth;
        y[i] = y[i] + u.vy[i] * sixth;
        vx[i] = vx[i] + u.ax[i] * sixth;
        vy[i] = vy[i] + u.ay[i] * sixth;
    }
}

// Classical RK4 on (x, v) with x' = v, v' = F(v)/m. Forces do not depend on position,
// so each stage needs only the trial velocity; the position stages are those velocities.
template <class T>
void update_rk4(World<T>& w, T h, bool imp) {
    State<T>& s = w.state;
    StepScratch<T>& sc = w.scratch;
    const T* m = w.plan->props.mass.data();
    const std::size_t n = s.size();
    const T half = h / T(2), sixth = h / T(6);
    const Rk4Sums<T> u{sc.ax_sum.data(), sc.ay_sum.data(), sc.vx_sum.data(), sc.vy_sum.data(), sc.svx.data(),
                       sc.svy.data()};
    // Stage 1 at v0.
    eval_forces(w, w.forces, s.vx.data(), s.vy.data(), imp);
    with_active_isa([&]() EULERLAB_HOT_INLINE {
        rk4_first(n, half, sc.fx.data(), sc.fy.data(), m, s.vx.data(), s.vy.data(), u);
    });
    // Stages 2 and 3 at the midpoint, weight 2 each.
    for (int stage = 2; stage <= 3; ++stage) {
        eval_forces(w, w.forces, sc.svx.data(), sc.svy.data(), imp);
        const T step = stage == 2 ? half : h;
        with_active_isa([&]() EULERLAB_HOT_INLINE {
            rk4_middle(n, step, sc.fx.data(), sc.fy.data(), m, s.vx.data(), s.vy.data(), u);
        });
    }
    // Stage 4 at the end point.
    eval_forces(w, w.forces, sc.svx.data(), sc.svy.data(), imp);
    with_active_isa([&]() EULERLAB_HOT_INLINE {
        rk4_last(n, sixth, sc.fx.data(), sc.fy.data(), m, u, s.x.data(), s.y.data(), s.vx.data(), s.vy.data());
    });
}

// The air of the implicit drag update: whether it acts, whether a contact drops it, and
// its constants.
template <class T>
struct ImplicitAir {
    bool aero, drop;
    T half_rho, cd, wx, wy;
};

// The update below over __restrict arrays: the drag's branch becomes a select between the
// two values the branch would have kept, each formed by the same operations.
template <class T>
EULERLAB_HOT_INLINE inline void implicit_drag_kernel(std::size_t n, T h, ImplicitAir<T> a, const T* __restrict fx,
                                                     const T* __restrict fy, const T* __restrict m,
                                                     const T* __restrict area, const unsigned char* __restrict hit,
                                                     T* __restrict x, T* __restrict y, T* __restrict vx,
                                                     T* __restrict vy) {
    for (std::size_t i = 0; i < n; ++i) {
        T ux = vx[i] + (fx[i] / m[i]) * h;
        T uy = vy[i] + (fy[i] / m[i]) * h;
        if (a.aero) {
            const T qx = ux - a.wx, qy = uy - a.wy;
            const T q = std::sqrt(qx * qx + qy * qy);
            const T c = h * drag_constant(a.half_rho, area[i], a.cd) / m[i];
            const T speed = T(2) * q / (T(1) + std::sqrt(T(1) + T(4) * c * q));
            const T factor = T(1) / (T(1) + c * speed);
            const bool dragged = !(a.drop && hit[i]);
            ux = dragged ? a.wx + qx * factor : ux;
            uy = dragged ? a.wy + qy * factor : uy;
        }
        vx[i] = ux;
        vy[i] = uy;
        x[i] = x[i] + ux * h;
        y[i] = y[i] + uy * h;
    }
}

// Semi-implicit Euler with the quadratic drag taken at the END of the step:
//   v' = u - (h k/m)|v' - w|(v' - w),   u = v + h·(other forces)/m,
// w the air velocity (0 for still air). With q = v' - w and c = h k/m this is
// q(1 + c|q|) = u - w, so |q| solves c|q|² + |q| = |u - w|:
//   |q| = 2|u - w| / (1 + sqrt(1 + 4c|u - w|)),   q = (u - w)/(1 + c|q|).
// The factor 1/(1 + c|q|) lies in (0, 1] for every h: stable at any dt, and the
// terminal speed is the exact fixed point.
template <class T>
void update_implicit_drag(World<T>& w, T h, bool imp) {
    State<T>& s = w.state;
    StepScratch<T>& sc = w.scratch;
    const Plan<T>& p = *w.plan;
    const T* m = p.props.mass.data();
    const T* area = p.props.area.data();
    const std::size_t n = s.size();
    eval_forces(w, w.explicit_forces, s.vx.data(), s.vy.data(), imp);
    const bool relative = p.wind && p.wind->model == WindModel::relative;
    const bool aero = p.has_aero_drag();
    const bool drop = imp && !keeps_loads(w);  // the drag is dropped with the other loads
    T half_rho = T(0), cd = T(0), wx = T(0), wy = T(0);
    if (relative) {
        half_rho = p.wind->half_rho; cd = p.wind->cd;
        wx = p.wind->speed * p.wind->dir_x; wy = p.wind->speed * p.wind->dir_y;
    } else if (p.drag) {
        half_rho = p.drag->half_rho; cd = p.drag->cd;
    }
    with_active_isa([&]() EULERLAB_HOT_INLINE {
        implicit_drag_kernel(n, h, ImplicitAir<T>{aero, drop, half_rho, cd, wx, wy}, sc.fx.data(), sc.fy.data(), m,
                             area, sc.hit.data(), s.x.data(), s.y.data(), s.vx.data(), s.vy.data());
    });
}

}  // namespace

template <class T>
void update_free_flight(World<T>& w, IntegratorKind kind, T h, bool impacts_as_forces) {
    switch (kind) {
        case IntegratorKind::book: update_symplectic(w, h, impacts_as_forces, true); break;
        case IntegratorKind::symplectic:
        case IntegratorKind::substep:
        case IntegratorKind::adaptive: update_symplectic(w, h, impacts_as_forces, false); break;
        case IntegratorKind::euler: update_explicit_euler(w, h, impacts_as_forces); break;
        case IntegratorKind::heun: update_heun(w, h, impacts_as_forces); break;
        case IntegratorKind::rk4: update_rk4(w, h, impacts_as_forces); break;
        case IntegratorKind::implicit: update_implicit_drag(w, h, impacts_as_forces); break;
    }
}

template <class T>
long long substep_count(const World<T>& w, T dt) {
    if (w.drag_rate.empty()) return 1;  // no aerodynamic drag: nothing limits the step
    const Plan<T>& p = *w.plan;
    const AeroDrag<T> air = aero_drag(p);
    const State<T>& s = w.state;
    // The relative speed within the step stays below max(|q|, v_eq): constant forces
    // and drag drive it monotonically toward v_eq. Taking the speed at the step start
    // alone would let a particle at rest take one full step of strong wind.
    double rate = 0.0;  // largest k·speed/m (1/s)
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double q = std::hypot(double(s.vx[i]) - air.wx, double(s.vy[i]) - air.wy);
        rate = std::max(rate, w.drag_rate[i] * std::max(q, w.drag_speed_floor[i]));
    }
    if (!(rate > 0.0) || !std::isfinite(rate)) return 1;
    const double limit = p.run.substep_safety / rate;  // s
    if (double(dt) <= limit) return 1;
    constexpr double max_substeps = 1e6;  // a bound, so that a blow-up cannot hang the run
    return static_cast<long long>(std::min(max_substeps, std::ceil(double(dt) / limit)));
}

template void update_free_flight(World<float>&, IntegratorKind, float, bool);
template void update_free_flight(World<double>&, IntegratorKind, double, bool);
template long long substep_count(const World<float>&, float);
template long long substep_count(const World<double>&, double);

}  // namespace eulerlab
